// exercises: GLSL 1.20 HDR tone mapping chosen by a uniform int: Reinhard, exposure (1 - exp), Uncharted 2 filmic curve in a helper function, then gamma 1/2.2 via pow
#version 120

uniform sampler2D hdrBuffer;
uniform float exposure;
uniform int operator;

varying vec2 uv;

vec3 uncharted2(vec3 x)
{
    const float A = 0.15, B = 0.50, C = 0.10, D = 0.20, E = 0.02, F = 0.30;
    return ((x * (A * x + C * B) + D * E) / (x * (A * x + B) + D * F)) - E / F;
}

void main()
{
    vec3 hdr = texture2D(hdrBuffer, uv).rgb * (1.0 + 4.0 * exposure);
    vec3 mapped;
    if (operator == 1)
        mapped = hdr / (hdr + vec3(1.0));
    else if (operator == 2)
        mapped = vec3(1.0) - exp(-hdr);
    else
        mapped = uncharted2(hdr * 2.0) / uncharted2(vec3(11.2));
    gl_FragColor = vec4(pow(clamp(mapped, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
}
