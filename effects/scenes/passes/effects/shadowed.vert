#version 330 core
in vec3 position;
in vec3 normal;
in vec2 texcoord;
uniform mat4 modelToWorld;
uniform mat4 worldToView;
uniform mat4 viewToClip;
uniform mat4 lightWorldToClip;
out vec3 worldPos;
out vec3 worldNormal;
out vec4 lightClip;
out vec2 uv;
void main() {
    vec4 w = modelToWorld * vec4(position, 1.0);
    worldPos = w.xyz;
    worldNormal = mat3(modelToWorld) * normal;
    lightClip = lightWorldToClip * w;
    uv = texcoord;
    gl_Position = viewToClip * worldToView * w;
}
