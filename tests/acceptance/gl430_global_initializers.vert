// exercises: #version 430 core vertex globals initialised from uniforms and inputs (mat3 normalMatrix = mat3(transpose(inverse(view * model))), vec2 uv = aTexCoord), layout(location) inputs, explicit uniform locations
#version 430 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexCoord;

layout(location = 0) uniform mat4 model;
layout(location = 4) uniform mat4 view;
layout(location = 8) uniform mat4 projection;

mat4 modelView = view * model;
mat3 normalMatrix = mat3(transpose(inverse(modelView)));
vec2 uv = aTexCoord;

out vec3 vEyeNormal;
out vec3 vEyePos;
out vec2 vUv;

void main()
{
    vec4 eye = modelView * vec4(aPos, 1.0);
    vEyeNormal = normalMatrix * aNormal;
    vEyePos = eye.xyz;
    vUv = uv;
    gl_Position = projection * eye;
}
