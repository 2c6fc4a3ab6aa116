// exercises: GLSL 1.50 input interface block matched by block name (VertexData) with a different instance name (fs_in) than the vertex stage's, members read through the instance, an array member, a flat int member inside a block
#version 150

in VertexData {
    vec3 normal;
    vec2 uv;
    float weights[3];
    flat int id;
} fs_in;

out vec4 fragColor;

void main()
{
    float w = fs_in.weights[0] + fs_in.weights[1] + fs_in.weights[2];
    vec3 col = fs_in.normal * 0.4 + vec3(fs_in.uv, w * 0.25) * 0.5 + vec3(float(fs_in.id) * 0.05);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
