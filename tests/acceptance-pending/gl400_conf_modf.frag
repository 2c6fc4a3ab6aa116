// exercises: GLSL 4.00 modf on float and vector overloads: the fraction returned and the whole part through an out parameter, with positive and negative arguments (both parts keep the sign), used to tile the picture
// pending: E0300 GLSL error: Unknown function 'modf'
#version 400 core

uniform sampler2D tex;
in vec2 uv;
out vec4 fragColor;

void main()
{
    float whole;
    float fr = modf(uv.x * 5.0, whole);
    vec2 whole2;
    vec2 fr2 = modf(uv * 4.0 - 2.0, whole2);        // negative parts too
    vec3 whole3;
    vec3 fr3 = modf(vec3(uv, 0.5) * 3.0, whole3);
    vec3 col = textureLod(tex, vec2(fr, uv.y), 0.0).rgb * 0.6;
    col += vec3(whole / 5.0, abs(fr2.y) * 0.5 + (whole2.x + 2.0) * 0.1, fr3.x * 0.3 + whole3.y * 0.1) * 0.4;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
