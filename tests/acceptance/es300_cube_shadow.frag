#version 300 es
// exercises: ESSL 3.00 samplerCubeShadow with texture(samplerCubeShadow, vec4) compare lookups for an omnidirectional point-light shadow, precision highp samplerCubeShadow, light-space direction from a varying, distance-based reference depth, 3-tap kernel on constant offsets
precision mediump float;
precision highp samplerCubeShadow;

uniform samplerCubeShadow u_pointShadow;
uniform sampler2D u_albedo;
uniform vec3 u_lightPos;
uniform float u_farPlane;

in vec3 v_worldPos;
in vec3 v_normal;
in vec2 v_uv;
out vec4 o_color;

void main() {
    vec3 toFrag = v_worldPos - u_lightPos + vec3(0.0, 0.0, -0.01);
    float ref = clamp(length(toFrag) / (2.0 + 4.0 * u_farPlane), 0.0, 1.0);
    float lit = texture(u_pointShadow, vec4(toFrag, ref));
    lit += texture(u_pointShadow, vec4(toFrag + vec3(0.02, 0.0, 0.0), ref));
    lit += texture(u_pointShadow, vec4(toFrag + vec3(0.0, 0.02, 0.0), ref));
    lit /= 3.0;
    vec3 n = normalize(v_normal + vec3(0.0, 0.0, 1e-3));
    float ndl = max(dot(n, normalize(-toFrag)), 0.0);
    vec3 c = texture(u_albedo, v_uv).rgb;
    o_color = vec4(c * (0.25 + 0.75 * ndl * lit) , 1.0);
}
