// exercises: ES 1.00 fragment side of a sphere-map (matcap) pair: texture2D of the matcap at the interpolated sphere-map coordinate, Fresnel-style rim from the view-space normal, mix with a base colour, precision highp float
#version 100
precision highp float;

uniform sampler2D u_matcap;
uniform vec3 u_baseColor;

varying vec2 v_sphereUv;
varying vec3 v_viewNormal;
varying vec3 v_viewPos;

void main() {
    vec3 n = normalize(v_viewNormal + vec3(0.0, 0.0, 1e-3));
    vec3 v = normalize(-v_viewPos + vec3(0.0, 0.0, 1e-3));
    float rim = pow(1.0 - clamp(dot(n, v), 0.0, 1.0), 2.0);
    vec3 cap = texture2D(u_matcap, v_sphereUv).rgb;
    gl_FragColor = vec4(mix(u_baseColor, cap, 0.7) + vec3(0.3 * rim), 1.0);
}
