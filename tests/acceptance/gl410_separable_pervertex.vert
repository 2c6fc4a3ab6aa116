// exercises: #version 410 core a separable-program vertex stage (GL_ARB_separate_shader_objects style): out gl_PerVertex { vec4 gl_Position; } redeclared, layout(location) outputs matched by location, not by name, model-view-projection
#version 410 core
out gl_PerVertex {
    vec4 gl_Position;
};

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 texcoord;

layout(location = 0) out vec3 outNormal;
layout(location = 1) out vec2 outUv;

uniform mat4 modelViewProjection;
uniform mat3 normalMatrix;

void main()
{
    outNormal = normalMatrix * normal;
    outUv = texcoord;
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
