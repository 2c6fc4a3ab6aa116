#version 310 es
// exercises: ESSL 3.10 fragment side of a pair: layout(binding = 0) and layout(binding = 1) on two sampler2D uniforms, the shared std140 block read in this stage too, layout(location = 0) out
precision mediump float;

layout(binding = 0) uniform sampler2D u_albedo;
layout(binding = 1) uniform sampler2D u_mask;

layout(std140) uniform Material {
    vec4 tint;
    vec4 specular;
    float gloss;
} mat;

in vec2 v_uv;
in vec3 v_normal;
in vec4 v_tint;

layout(location = 0) out vec4 frag;

void main() {
    vec3 n = normalize(v_normal + vec3(v_uv - 0.5, 0.5));
    float ndl = max(dot(n, normalize(vec3(0.3, 0.5, 1.0))), 0.0);
    vec3 albedo = texture(u_albedo, v_uv).rgb;
    float mask = texture(u_mask, v_uv * 2.0).r;
    vec3 spec = (mat.specular.rgb + 0.2) * pow(ndl, 8.0 + 16.0 * mat.gloss) * mask;
    frag = vec4(clamp(albedo * clamp(v_tint.rgb, 0.0, 1.0) * (0.3 + 0.7 * ndl) + spec, 0.0, 1.0), 1.0);
}
