// exercises: GLSL 1.50 output interface block mixing `flat` ivec2 and uint members (the same on every vertex of a draw: a material and layer id from uniforms), a centroid vec2 and a smooth vec3 member, an instance name
#version 150

uniform mat4 modelViewProjection;
uniform int materialId;
uniform uint layerMask;

in vec3 position;
in vec3 normal;
in vec2 texcoord;

out Surface {
    flat ivec2 material;
    flat uint layers;
    centroid vec2 uv;
    smooth vec3 normal;
} vs;

void main()
{
    vs.material = ivec2(materialId, materialId * 2 + 1);
    vs.layers = layerMask | 4u;
    vs.uv = texcoord;
    vs.normal = normal;
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
