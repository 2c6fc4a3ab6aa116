// exercises: ES 1.00 operators: pre/post ++ and --, ternary ?:, comma operator in a for-loop header and as an expression statement, logical ^^ && || !, unary minus, compound += -= *= /=, swizzles in xyzw/rgba/stpq sets, swizzle lvalues (c.bgr = ..., v.yx += ...), repeated-component rvalue swizzles, vector * scalar and vector * vector
#version 100
precision mediump float;

uniform vec4 u_params;
uniform sampler2D u_tex;

varying vec2 v_uv;

void main()
{
    vec4 t = texture2D(u_tex, v_uv);
    vec4 c = t.bgra;
    c.rg = t.gr * 0.9;
    c.bgr = mix(c.rgb, t.stp, 0.5);
    vec2 v = v_uv.yx;
    v.yx += vec2(0.1, 0.2);
    v *= 0.8;
    v -= -vec2(0.05);
    v /= 1.2;
    vec3 rep = t.xxy * 0.5 + v_uv.ttt * 0.5;
    int i = 0;
    int j = i++;          // j = 0, i = 1
    int k = ++i;          // k = 2, i = 2
    int m = i--;          // m = 2, i = 1
    --i;                  // i = 0
    float f = 1.0;
    f++;
    float g;
    f += 0.5, g = f * 0.25;          // comma expression statement: g = 0.625
    float acc = 0.0;
    int a, b;
    for (a = 0, b = 3; a < 3; a++, b--)
        acc += float(a * b) * 0.1;    // 0 + 0.2 + 0.2
    bool left = v_uv.x < 0.5;
    bool top = v_uv.y >= 0.5;
    bool checker = left ^^ top;
    bool both = left && top || !left && !top;
    float sel = checker ? u_params.x : u_params.y;
    vec3 outc = c.rgb * sel + rep * 0.3;
    outc += vec3(float(j), float(k), float(m + i)) * 0.05;
    outc.b += both ? 0.1 : 0.0;
    outc *= g + acc;
    outc.xy = outc.yx * vec2(0.9, 1.0) + v * 0.1;
    gl_FragColor = vec4(clamp(outc, 0.0, 1.0), t.a);
}
