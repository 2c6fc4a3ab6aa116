// exercises: GLSL 1.20 out and inout arguments that are not plain variables: an array element a[i], a swizzle v.zx (copied back through the swizzle), a matrix column m[1], a struct member s.c, a global passed as inout while the callee also reads the global (it still sees the old value: copy-in/copy-out)
// pending: E0901 internal error: a dependency panicked: entered unreachable code: Expression [23] is not cached! (an array element a[i], a matrix column m[1] or a struct member s.c passed as an out/inout argument; a swizzle v.zx and a global work)
#version 120

uniform float gain;
varying vec2 uv;

struct S { vec3 c; float k; };

float g = 0.5;

void twiceInout(inout vec2 p) { p *= 2.0; }
void setOut(out float x, float v) { x = v; }
void bumpColumn(inout vec2 col) { col += vec2(0.1, 0.2); }
void scaleMember(inout vec3 c, float k) { c *= k; }
float readGlobalWhileInout(inout float x)
{
    x = 0.9;
    return g;                 // the global is not written until the call returns
}

void main()
{
    float a[3];
    a[0] = 0.1; a[1] = 0.2; a[2] = 0.3;
    int i = 1;
    setOut(a[i], uv.x);
    vec4 v = vec4(uv, 0.2, 0.4);
    twiceInout(v.zx);         // z = 0.4, x = 2 * uv.x
    mat2 m = mat2(0.1, 0.2, 0.3, 0.4);
    bumpColumn(m[1]);
    S s = S(vec3(uv, 0.5), 0.0);
    scaleMember(s.c, gain);
    float before = readGlobalWhileInout(g);
    vec3 col;
    col.r = a[1] * 0.5 + a[0] + v.x * 0.2;
    col.g = v.z * 0.5 + m[1].y * 0.4 + s.c.y * 0.3;
    col.b = before * 0.4 + g * 0.3 + s.c.z * 0.3;
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
