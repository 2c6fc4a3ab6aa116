// exercises: GLSL 1.50 early `return` from main (the output written before it) under a uniform bool and a varying test, the lookup done before the branch, a helper with several returns
#version 150

uniform bool debugUV;
uniform sampler2D image;

in vec2 uv;
out vec4 fragColor;

float band(float x)
{
    if (x < 0.25) return 0.2;
    if (x < 0.5) return 0.45;
    if (x < 0.75) return 0.7;
    return 0.95;
}

void main()
{
    vec4 t = texture(image, uv);
    fragColor = vec4(uv, 0.5, 1.0);
    if (debugUV && uv.x < 0.3)
        return;
    fragColor = vec4(t.rgb * band(uv.y), 1.0);
}
