#version 300 es
// exercises: ESSL 3.00 fragment side of a pair sharing a std140 uniform block with the vertex shader, int member in a block used in a uniform ternary, sun direction with a constant fallback added before normalize
precision mediump float;
precision highp int;

layout(std140) uniform Frame {
    mat4 viewProjection;
    vec4 sunDirection;
    vec3 ambient;
    float exposure;
    int debugMode;
} frame;

uniform sampler2D u_albedo;

in vec3 v_normal;
in vec2 v_uv;
in vec4 v_tint;

out vec4 o_color;

void main() {
    vec3 n = normalize(v_normal + vec3(v_uv - 0.5, 0.2));
    vec3 sun = normalize(frame.sunDirection.xyz + vec3(0.3, 0.4, 0.8));
    float ndl = max(dot(n, sun), 0.0);
    vec3 albedo = texture(u_albedo, v_uv).rgb * clamp(v_tint.rgb, 0.0, 1.0);
    vec3 c = albedo * (frame.ambient + 0.2 + ndl) * (1.0 + frame.exposure);
    c = frame.debugMode == 7 ? n * 0.5 + 0.5 : c;
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
