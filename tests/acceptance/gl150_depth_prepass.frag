// exercises: GLSL 1.50 fragment stage of a depth-prepass pair: linearised view depth banding from the view-space position, texture()
#version 150

uniform sampler2D tex;

in vec3 viewPos;
in vec2 uv;
out vec4 fragColor;

void main()
{
    float depth = -viewPos.z;
    float bands = 0.5 + 0.5 * sin(depth * 12.0);
    fragColor = vec4(texture(tex, uv).rgb * (0.6 + 0.4 * bands), 1.0);
}
