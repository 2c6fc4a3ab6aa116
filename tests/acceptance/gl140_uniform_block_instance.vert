// exercises: GLSL 1.40 uniform blocks with instance names (camera.view, object.model), std140 layout, a mat3 normal matrix in a block, in/out
#version 140

layout(std140) uniform Camera {
    mat4 view;
    mat4 projection;
    vec4 position;
} camera;

uniform Object {
    mat4 model;
    mat3 normalMatrix;
    vec4 tint;
} object;

in vec3 position;
in vec3 normal;
in vec2 texCoord;

out vec3 worldNormal;
out vec3 toCamera;
out vec2 uv;
out vec4 color;

void main()
{
    vec4 world = object.model * vec4(position, 1.0);
    worldNormal = object.normalMatrix * normal;
    toCamera = camera.position.xyz - world.xyz;
    uv = texCoord;
    color = object.tint;
    gl_Position = camera.projection * camera.view * world;
}
