#version 330
// Uniform names Rust cannot take as they are (see names.ron).
uniform float match;
uniform float self;
uniform vec3 lightPos;
uniform vec3 light_pos;
uniform float _2x[3];
uniform mat4 bones[40];
in vec2 uv;
out vec4 color;
void main()
{
    vec3 c = lightPos * match + light_pos * self + vec3(_2x[0], _2x[1], _2x[2]);
    int i = int(uv.x * 39.0);
    color = bones[i] * vec4(c, 1.0);
}
