// exercises: GLSL 1.10 exponential built-ins: pow, exp, log, exp2, log2, sqrt, inversesqrt, on float and vector arguments kept positive (no negative bases, no log of zero)
#version 110

uniform float exposure;
uniform vec3 gammaRGB;

varying vec3 radiance;
varying vec2 uv;

void main()
{
    vec3 x = radiance + 0.05;                 // strictly positive
    vec3 curve = pow(x, gammaRGB + 0.5);      // vec3 base, vec3 exponent
    float glow = pow(uv.x + 0.1, 2.2);        // float form

    vec3 e = exp(-x * exposure * 2.0);
    vec3 l = log(x + 1.0) / log(2.5);
    vec2 e2 = exp2(-vec2(uv.x, uv.y) * 3.0);
    float octave = log2(1.0 + uv.y * 7.0) / 3.0;

    float r = sqrt(uv.x * uv.x + uv.y * uv.y) * 0.7;
    vec2 inv = inversesqrt(vec2(1.0) + uv * 3.0);

    vec3 color = curve * 0.4 + (1.0 - e) * 0.3 + l * 0.2;
    color += vec3(e2.x, e2.y, octave) * 0.15 + vec3(glow * 0.1);
    color = color * (0.6 + 0.4 * inv.x) + vec3(0.1 * r, 0.05 * inv.y, 0.0);
    gl_FragColor = vec4(clamp(color, 0.0, 1.0), 1.0);
}
