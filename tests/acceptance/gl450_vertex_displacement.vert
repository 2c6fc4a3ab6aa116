// exercises: #version 450 core a vertex-stage displacement with texture() (implicit LOD in a vertex shader means level 0), a swizzled normal offset, vertex colour out, gl_Position from modelViewProjection
#version 450 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexCoords;
layout(location = 3) in vec4 aColor;

layout(binding = 0) uniform sampler2D displacementMap;
uniform mat4 modelViewProjection;
uniform float displacement;

layout(location = 0) out vec4 vColor;
layout(location = 1) out vec2 vUv;

void main()
{
    float h = texture(displacementMap, aTexCoords).r;
    vec3 p = aPos + aNormal * h * displacement * 0.3;
    vColor = vec4(aColor.rgb * (0.5 + h * 0.5), aColor.a);
    vUv = aTexCoords;
    gl_Position = modelViewProjection * vec4(p, 1.0);
}
