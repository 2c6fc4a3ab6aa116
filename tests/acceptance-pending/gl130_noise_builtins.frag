// exercises: GLSL 1.30 noise1/noise2/noise3/noise4 built-ins (deprecated in 1.30, still part of the language; many drivers return 0) added as a small perturbation to a procedural marble
// pending: E0300 GLSL error: Unknown function 'noise1' (noise values are implementation-defined: an oracle comparison would need them to be 0 as Mesa returns)
#version 130

in vec2 uv;
out vec4 fragColor;

void main()
{
    float n = noise1(uv.x * 4.0);
    vec2 n2 = noise2(uv * 4.0);
    vec3 n3 = noise3(vec3(uv, 0.5));
    vec4 n4 = noise4(vec4(uv, 0.25, 0.75));
    float turb = n + 0.5 * (n2.x + n3.y + n4.z);
    float marble = 0.5 + 0.5 * sin(uv.x * 10.0 + turb);
    fragColor = vec4(vec3(marble) * vec3(0.9, 0.85, 0.8), 1.0);
}
