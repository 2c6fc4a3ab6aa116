// exercises: GLSL 1.20 matrix * vector against vector * matrix in the vertex stage: a rotation built column by column applied as rot * p and as p * transpose(rot) (the same), a non-square mat2x3 * vec2 and the uniform matrix chain projection * view * model * p
#version 120

uniform mat4 projection;
uniform mat4 view;
uniform mat4 model;

attribute vec3 position;
attribute vec2 texcoord;

varying vec3 colour;

void main()
{
    float c = 0.8;
    float s = 0.6;
    mat3 rot = mat3(c, s, 0.0,       // first column
                    -s, c, 0.0,
                    0.0, 0.0, 1.0);
    vec3 a = rot * position;
    vec3 b = position * transpose(rot);
    mat2x3 lift = mat2x3(0.5, 0.2, 0.1, 0.1, 0.4, 0.3);
    vec3 l = lift * texcoord;
    colour = vec3(a.xy * 0.4 + 0.5, 0.5) * 0.6 + l * 0.4 + vec3(length(a - b) * 10.0);
    gl_Position = projection * view * model * vec4(a * 0.9, 1.0);
}
