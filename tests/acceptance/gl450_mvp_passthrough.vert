// exercises: #version 450 core a pass-through vertex stage: uv out at layout(location = 0), position through a modelViewProjection uniform (the scene camera)
#version 450 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUv;
layout(location = 0) out vec2 vUv;

uniform mat4 modelViewProjection;

void main()
{
    vUv = aUv;
    gl_Position = modelViewProjection * vec4(aPos, 1.0);
}
