// exercises: #version 410 core GLSL's copy-in/copy-out parameter semantics: one variable passed to two inout parameters (the last copy-out wins), an out parameter bound to a swizzle (v.yx) and to an array element, a post-increment on a swizzled component, a compound assignment whose array index has a side effect (evaluated once), m *= n as m = m * n and v *= m as v = v * m
// pending: E0302 an out parameter bound to a swizzle (split(vUv.y, v.y, v.x)) gives WGSL that does not parse: cannot take the address of a vector component; an out parameter bound to an array element (split(0.8, arr[2], arr[0])) makes naga panic: E0901 internal error: Expression [35] is not cached!
#version 410 core
uniform sampler2D baseMap;

in vec2 vUv;
out vec4 FragColor;

void twice(inout float a, inout float b)
{
    a = a + 1.0;
    b = b * 2.0;
}

void split(float x, out float lo, out float hi)
{
    lo = x * 0.25;
    hi = x * 0.75;
}

void main()
{
    float x = vUv.x;
    twice(x, x);                        // copy-out of b last: x = 2 * vUv.x
    vec2 v = vec2(0.0);
    split(vUv.y, v.y, v.x);             // v = (0.75, 0.25) * vUv.y
    float arr[3] = float[3](0.1, 0.2, 0.3);
    split(0.8, arr[2], arr[0]);         // arr = (0.6, 0.2, 0.2)
    vec3 w = vec3(0.2);
    w.y++;                              // 1.2
    int i = 0;
    arr[i++] += 0.1;                    // arr[0] = 0.7, i = 1
    mat2 m = mat2(1.0, 0.0, 0.5, 1.0);  // shear: columns (1,0), (0.5,1)
    mat2 n = mat2(0.0, 1.0, -1.0, 0.0); // rotation by 90 degrees
    m *= n;                             // m * n
    vec2 r = vec2(0.6, 0.2);
    r *= m;                             // row vector times m
    vec3 base = texture(baseMap, vUv).rgb;
    vec3 c = base * 0.4 + vec3(x * 0.3, v) + vec3(arr[0], arr[2], w.y - 1.0) * 0.3;
    c += vec3(float(i) * 0.05, r * 0.25 + 0.25) * 0.5;
    FragColor = vec4(c, 1.0);
}
