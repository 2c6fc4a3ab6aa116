#version 330
in vec2 uv;
uniform sampler2D albedo;
out vec4 fragColor;
void main() {
    fragColor = texture(albedo, uv);
}
