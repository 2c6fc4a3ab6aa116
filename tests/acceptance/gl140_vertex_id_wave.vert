// exercises: GLSL 1.40 gl_VertexID and gl_InstanceID in arithmetic (no array indexing): a per-vertex phase from the vertex index, int % and / on gl_VertexID, instance offset (0 for a single draw), smooth outputs
#version 140

uniform mat4 modelViewProjection;

in vec3 position;
in vec2 texcoord;

out vec2 uv;
out float vertexPhase;

void main()
{
    int column = gl_VertexID % 5;
    int row = gl_VertexID / 5;
    vertexPhase = float(column * 3 + row) / 16.0;
    vec3 p = position;
    p.z += 0.05 * sin(vertexPhase * 6.2831853) + 0.1 * float(gl_InstanceID);
    uv = texcoord;
    gl_Position = modelViewProjection * vec4(p, 1.0);
}
