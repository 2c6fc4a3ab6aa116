#version 320 es
// exercises: ESSL 3.20 fragment side of a pair: input interface block matched by block name with a different instance name (in VertexData { ... } fs_in), flat int member selecting a tint from a local vec3[4] array
precision mediump float;

uniform sampler2D u_tex;

in VertexData {
    vec3 normal;
    vec2 uv;
    flat int quadrant;
} fs_in;

out vec4 o_color;

void main() {
    vec3 tints[4] = vec3[4](vec3(1.0, 0.8, 0.8), vec3(0.8, 1.0, 0.8), vec3(0.8, 0.8, 1.0), vec3(1.0, 1.0, 0.7));
    vec3 n = normalize(fs_in.normal + vec3(fs_in.uv - 0.5, 0.3));
    float ndl = max(dot(n, normalize(vec3(0.2, 0.4, 1.0))), 0.0);
    vec3 c = texture(u_tex, fs_in.uv).rgb * tints[clamp(fs_in.quadrant, 0, 3)];
    o_color = vec4(c * (0.3 + 0.7 * ndl), 1.0);
}
