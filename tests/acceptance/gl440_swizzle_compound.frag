// exercises: #version 440 core swizzles in all three name sets (xyzw, rgba, stpq), repeated-component rvalue swizzles, swizzle write masks, swizzle of a swizzle, compound assignment on swizzles (+=, *=), pre/post ++ and -- on ints and floats, the comma operator in an assignment and in a for header, ^^, !, unary minus, ternary chains
#version 440 core
uniform sampler2D colorMap;
uniform vec4 params;

in vec2 vUv;
in vec4 vColor;
out vec4 FragColor;

void main()
{
    vec4 t = texture(colorMap, vUv);
    vec4 c = t.bgra;
    c.xy = t.yx;
    c.ba *= vec2(0.5, 1.0);
    c.rg += vColor.gr * 0.25;
    vec3 s = vColor.stp.pts;
    vec4 rep = vColor.xxyy * 0.5 + vColor.zwzw.yxwz * 0.25;
    vec2 ss = rep.wzyx.xy;

    int i = 2;
    int j = i++;                 // j = 2, i = 3
    int k = --i * 3;             // i = 2, k = 6
    float f = params.x;
    f++;
    f--;
    float g;
    g = (f += 0.25, f * 0.5);
    int a, b;
    for (a = 0, b = 4; a < b; ++a, --b)
        g += 0.01;
    bool odd = (k > 5) ^^ (j < 1);
    bool neither = !(odd && false);
    float sel = odd ? 0.2 : neither ? 0.1 : 0.0;

    vec3 color = c.rgb * 0.6 + s * 0.15 + vec3(ss, -(-g)) * 0.1 + sel;
    color.g -= float(k - j - i) * 0.02;
    FragColor = vec4(color, 1.0);
}
