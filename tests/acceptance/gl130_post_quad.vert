// exercises: GLSL 1.30 full-screen quad vertex stage for post-processing: positions straight to clip space (scaled to cover the frame), uv from position * 0.5 + 0.5
#version 130

in vec2 position;

out vec2 texCoord;

void main()
{
    vec2 p = position * 1.25;
    texCoord = p * 0.5 + 0.5;
    gl_Position = vec4(p, 0.0, 1.0);
}
