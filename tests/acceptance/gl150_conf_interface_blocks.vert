// exercises: GLSL 1.50 output interface block with an instance name holding a vec3, a vec2, a float array and a flat int, block members written through the instance (vs_out.member), an array member written in a loop, paired with its fragment shader
#version 150

uniform mat4 modelViewProjection;
in vec3 position;
in vec3 normal;
in vec2 texcoord;

out VertexData {
    vec3 normal;
    vec2 uv;
    float weights[3];
    flat int id;
} vs_out;

void main()
{
    vs_out.normal = normal * 0.5 + 0.5;
    vs_out.uv = texcoord;
    for (int i = 0; i < 3; i++)
        vs_out.weights[i] = texcoord.x * float(i + 1) / 3.0;
    vs_out.id = 2;
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
