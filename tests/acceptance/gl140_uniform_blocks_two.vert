// exercises: GLSL 1.40 two std140 uniform blocks without instance names (a per-frame Camera block and a per-object Transform block) feeding the transform, a uniform float outside any block, gl_Position from their product
#version 140

layout(std140) uniform Camera {
    mat4 view;
    mat4 projection;
    vec4 cameraPos;
};

layout(std140) uniform Transform {
    mat4 model;
    vec4 objectTint;
};

uniform float inflate;

in vec3 position;
in vec3 normal;
in vec2 texcoord;

out vec3 worldNormal;
out vec3 toCamera;
out vec2 uv;

void main()
{
    vec4 world = model * vec4(position + normal * inflate * 0.05, 1.0);
    worldNormal = mat3(model) * normal;
    toCamera = cameraPos.xyz - world.xyz + objectTint.rgb * 0.1;
    uv = texcoord;
    gl_Position = projection * view * world;
}
