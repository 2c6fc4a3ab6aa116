// exercises: GLSL 1.10 ++ and -- on vector components and swizzle-free lvalues (v.x++, --v.y), on matrix elements (m[1][0]++), on whole vectors (v++), on a struct member, used both as statements and inside expressions (the pre/post value difference)
#version 110

struct Counter {
    float value;
};

varying vec3 color;

void main()
{
    vec3 v = color;
    float before = v.x++;            // the old x
    float after = --v.y;             // the new y
    mat2 m = mat2(0.2);
    m[1][0]++;                       // 1.0
    vec2 w = vec2(0.1, 0.3);
    w++;                             // (1.1, 1.3)
    w--;
    w--;                             // (0.1, 0.3) - 1.0 = (-0.9, -0.7)
    Counter c = Counter(0.5);
    c.value--;                       // -0.5
    vec3 outColor = vec3(before, after + 1.0, v.z) * 0.6
                  + vec3(m[1][0] * 0.1, -w.x * 0.2, -c.value * 0.2) + vec3(v.x - 1.0) * 0.2;
    gl_FragColor = vec4(clamp(outColor, 0.0, 1.0), 1.0);
}
