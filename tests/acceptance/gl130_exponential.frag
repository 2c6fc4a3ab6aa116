// exercises: GLSL 1.30 exponential built-ins pow (positive bases only), exp, log, exp2, log2, sqrt, inversesqrt on float and vector arguments, all on positive, non-zero inputs
#version 130

uniform float gamma;
uniform vec3 tint;

in vec2 texCoord;
in vec3 shade;
out vec4 fragColor;

void main()
{
    vec3 base = shade * 0.9 + 0.05;              // strictly positive
    vec3 g = pow(base, vec3(1.0 / (gamma + 1.4)));
    float e = exp(-3.0 * texCoord.x);
    float l = log(1.0 + 4.0 * texCoord.y) / log(5.0);
    vec2 e2 = exp2(texCoord * 3.0 - 3.0);
    float l2 = log2(1.0 + 7.0 * base.g) / 3.0;
    vec3 r = sqrt(base);
    vec3 ir = inversesqrt(base + 1.0);
    vec3 col = g * 0.4 + tint * 0.2 * e + vec3(l, e2) * 0.2 + 0.1 * vec3(l2) + 0.1 * r * ir;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
