// exercises: GLSL 1.20 float literal forms: trailing dot (1.), leading dot (.5), exponents with and without sign and in either case (1e3, 1.5E-2, 2e+1, 25E-1), exponent without a fraction (5e-1), f/F suffix (1.20+: 0.5f, 2.0F, 1e-1f), integer-valued floats (0.0, 100.0), a leading-zero float 00.25
#version 120

varying vec2 uv;

void main()
{
    float a = 1.;
    float b = .5;
    float c = 1e3 / 1000.0;          // 1
    float d = 1.5E-2 * 20.0;         // 0.3
    float e = 2e+1 / 40.0;           // 0.5
    float f = 25E-1 - 2.0;           // 0.5
    float g = 5e-1;
    float h = 0.5f + 2.0F - 2.0;     // 0.5
    float k = 1e-1f * 5.0;           // 0.5
    float m = 00.25 * 2.0;           // 0.5
    float ok = (a == c && b == e && e == f && f == g && g == h && m == b) ? 1.0 : 0.0;
    vec3 col = vec3(uv.x * a, uv.y * b + d, (k + uv.x * uv.y) * 0.5);
    col = mix(vec3(1.0, 0.0, 1.0), col, ok);
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
