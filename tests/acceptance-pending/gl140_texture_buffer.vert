// exercises: GLSL 1.40 samplerBuffer: per-vertex offsets fetched from a buffer texture with texelFetch(samplerBuffer, int) indexed by gl_VertexID, textureSize of the buffer
// pending: E0206 samplerBuffer is not supported: effects sample sampler2D and samplerCube
#version 140

uniform samplerBuffer offsets;
uniform mat4 modelViewProjection;

in vec3 position;

out float shade;

void main()
{
    int n = textureSize(offsets);
    vec4 o = texelFetch(offsets, gl_VertexID % max(n, 1));
    shade = 0.5 + 0.5 * o.x;
    gl_Position = modelViewProjection * vec4(position + o.xyz * 0.05, 1.0);
}
