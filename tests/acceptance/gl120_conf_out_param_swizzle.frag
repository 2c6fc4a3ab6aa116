// exercises: GLSL 1.20 out and inout arguments that are swizzles (copied back through the swizzle: p.zx, q.wy) and globals (a global passed as inout while the callee also reads the global: it still sees the old value, copy-in/copy-out), an out argument written only by the callee
#version 120

uniform float gain;
varying vec2 uv;

float g = 0.5;

void twiceInout(inout vec2 p) { p *= 2.0; }
void setOut(out vec2 x, float v) { x = vec2(v, 1.0 - v); }
float readGlobalWhileInout(inout float x)
{
    x = 0.9;
    return g;                 // the global is not written until the call returns
}

void main()
{
    vec4 v = vec4(uv, 0.2, 0.4);
    twiceInout(v.zx);         // z = 0.4, x = 2 * uv.x
    vec4 q = vec4(0.0, 0.0, 0.0, gain);
    setOut(q.wy, uv.y);       // w = uv.y, y = 1 - uv.y
    float before = readGlobalWhileInout(g);
    vec3 col;
    col.r = v.x * 0.4 + v.z * 0.5;
    col.g = q.w * 0.5 + q.y * 0.3 + v.y * 0.2;
    col.b = before * 0.4 + g * 0.3 + q.x + v.w * 0.3;
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
