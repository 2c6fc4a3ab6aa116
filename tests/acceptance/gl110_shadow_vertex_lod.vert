// exercises: GLSL 1.10 vertex-stage shadow lookups with explicit LOD: shadow2DLod and shadow2DProjLod on a sampler2DShadow (per-vertex shadowing of a coarse mesh)
#version 110
#extension GL_ARB_shader_texture_lod : require

uniform sampler2DShadow shadowMap;
uniform mat4 modelViewProjection;

attribute vec3 position;
attribute vec2 texcoord;

varying float vShadow;

void main()
{
    float a = shadow2DLod(shadowMap, vec3(texcoord, 0.5), 0.0).r;
    float b = shadow2DProjLod(shadowMap, vec4(texcoord, 0.4, 1.0), 0.0).r;
    vShadow = 0.3 + 0.35 * (a + b);
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
