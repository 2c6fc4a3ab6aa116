// exercises: GLSL 1.30 vertex stage for a depth-fog pass: the plane tilted away and projected by a perspective matrix built in the shader (clip w from 1.4 to 2.6, NDC z around 0), texcoord passthrough
#version 130

in vec3 position;
in vec2 texcoord;

out vec2 uv;

void main()
{
    const mat4 perspective = mat4(1.5, 0.0, 0.0, 0.0,
                                  0.0, 1.5, 0.0, 0.0,
                                  0.0, 0.0, -1.2, -1.0,
                                  0.0, 0.0, -2.2, 0.0);
    uv = texcoord;
    gl_Position = perspective * vec4(position.x, 0.6 * position.y, -2.0 - 0.75 * position.y, 1.0);
}
