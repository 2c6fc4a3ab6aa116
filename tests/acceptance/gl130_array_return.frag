// exercises: GLSL 1.30 functions returning arrays (float[3] f()), arrays as in and out parameters, an array-of-vec3 inout parameter modified in place, array assignment from a function result, .length() of a parameter array
#version 130

float[3] kernel(float sharpness)
{
    float k = 0.25 + 0.5 * sharpness;
    return float[3]((1.0 - k) * 0.5, k, (1.0 - k) * 0.5);
}

void normalise(inout vec3 colors[3], out float total)
{
    total = 0.0;
    for (int i = 0; i < colors.length(); i++)
        total += colors[i].g;
    for (int i = 0; i < colors.length(); i++)
        colors[i] /= max(total, 0.1);
}

uniform sampler2D image;
uniform float sharpness;

in vec2 uv;
out vec4 fragColor;

void main()
{
    float w[3];
    w = kernel(sharpness);
    vec3 taps[3];
    taps[0] = texture(image, uv - vec2(0.02, 0.0)).rgb + 0.05;
    taps[1] = texture(image, uv).rgb + 0.05;
    taps[2] = texture(image, uv + vec2(0.02, 0.0)).rgb + 0.05;
    vec3 raw = taps[0] * w[0] + taps[1] * w[1] + taps[2] * w[2];
    float total;
    normalise(taps, total);
    vec3 c = mix(raw, (taps[0] + taps[1] + taps[2]) * 0.3, 0.3) + 0.02 * total;
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
