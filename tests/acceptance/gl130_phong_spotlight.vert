// exercises: GLSL 1.30 per-pixel spotlight lab, vertex stage: model/view/projection uniforms, normalMatrix uniform, view-space position and normal outputs, texcoord passthrough
#version 130

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform mat3 normalMatrix;

in vec3 position;
in vec3 normal;
in vec2 texcoord;

out vec3 vPos;
out vec3 vNormal;
out vec2 vUV;

void main()
{
    vec4 viewPos = view * model * vec4(position, 1.0);
    vPos = viewPos.xyz;
    vNormal = normalMatrix * normal;
    vUV = texcoord;
    gl_Position = projection * viewPos;
}
