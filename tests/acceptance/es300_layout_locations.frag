#version 300 es
// exercises: ESSL 3.00 layout(location = 0) out vec4 fragment output, varyings from the paired vertex shader, half-Lambert lighting times vertex colour and a texture
precision mediump float;

uniform sampler2D u_diffuse;
uniform vec3 u_lightDir;

in vec4 v_color;
in vec3 v_normal;
in vec2 v_uv;

layout(location = 0) out vec4 out_color;

void main() {
    vec3 n = normalize(v_normal + vec3(0.0, 0.0, 1e-3));
    float hl = dot(n, normalize(u_lightDir + vec3(0.3, 0.3, 0.5))) * 0.5 + 0.5;
    vec4 tex = texture(u_diffuse, v_uv);
    out_color = vec4(tex.rgb * v_color.rgb * (0.3 + 0.7 * hl * hl), tex.a * v_color.a);
}
