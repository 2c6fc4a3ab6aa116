// exercises: ES 1.00 WebGL water effect: two scrolling normal-map samples (texture2D with time-offset uv, repeat wrapping), precision highp float, refraction-style uv distortion of a scene texture, Fresnel mix with a sky colour, concentric ripples from sin of a bounded distance
#version 100
precision highp float;

uniform sampler2D u_normalMap;
uniform sampler2D u_scene;
uniform float u_time;
uniform vec3 u_skyColor;

varying vec2 v_uv;
varying vec3 v_view;

void main() {
    float t = fract(u_time * 0.05);
    vec3 n1 = texture2D(u_normalMap, v_uv * 2.0 + vec2(t, 0.5 * t)).rgb * 2.0 - 1.0;
    vec3 n2 = texture2D(u_normalMap, v_uv * 3.0 - vec2(0.3 * t, t)).rgb * 2.0 - 1.0;
    float ripple = sin(length(v_uv - 0.5) * 40.0 - t * 6.28318) * 0.02;
    vec3 n = normalize(n1 + n2 + vec3(ripple, ripple, 3.0));
    vec3 scene = texture2D(u_scene, v_uv + n.xy * 0.008).rgb;
    vec3 v = normalize(v_view + vec3(0.0, 0.0, 1.0));
    float fresnel = pow(1.0 - clamp(dot(n, v), 0.0, 1.0), 3.0);
    gl_FragColor = vec4(mix(scene * vec3(0.8, 0.95, 1.0), u_skyColor, 0.2 + 0.6 * fresnel), 1.0);
}
