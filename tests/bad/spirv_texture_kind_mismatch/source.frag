#version 330
in vec2 uv;
uniform samplerCube diffuseMap;
out vec4 fragColor;
void main() {
    fragColor = texture(diffuseMap, vec3(uv, 1.0));
}
