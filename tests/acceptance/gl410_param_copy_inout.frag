// exercises: #version 410 core copy-in/copy-out parameters: two inout parameters, out parameters bound to locals then stored into array elements, a post-increment on a swizzled component (w.y++), a compound assignment to an array element, m *= n as m = m * n and v *= m as v = v * m (row vector)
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
    float y = vUv.y;
    twice(x, y);                        // x + 1, y * 2
    x = (x - 1.0) * 0.5 + y * 0.25;
    float vlo, vhi;
    split(vUv.y, vlo, vhi);
    vec2 v = vec2(vhi, vlo);            // (0.75, 0.25) * vUv.y
    float arr[3] = float[3](0.1, 0.2, 0.3);
    float a0, a2;
    split(0.8, a2, a0);
    arr[0] = a0;                        // arr = (0.6, 0.2, 0.2)
    arr[2] = a2;
    vec3 w = vec3(0.2);
    w.y++;                              // 1.2
    int i = 0;
    arr[i] += 0.1;                      // arr[0] = 0.7
    i++;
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
