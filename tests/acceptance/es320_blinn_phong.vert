#version 320 es
// exercises: ESSL 3.20 Blinn-Phong pair, vertex side: model/view/projection uniforms, mat3 normal matrix via transpose(inverse()), view-space position, out varyings matched by name
in vec3 aPos;
in vec3 aNormal;
in vec2 aTexCoords;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

out vec3 FragPos;
out vec3 Normal;
out vec2 TexCoords;

void main() {
    FragPos = vec3(model * vec4(aPos, 1.0));
    Normal = transpose(inverse(mat3(model))) * aNormal;
    TexCoords = aTexCoords;
    gl_Position = projection * view * vec4(FragPos, 1.0);
}
