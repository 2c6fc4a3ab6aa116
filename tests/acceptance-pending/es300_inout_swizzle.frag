#version 300 es
// exercises: ESSL 3.00 parameter passing: inout with a swizzled argument (v.zx) copied in and written back to the right components, out parameter to a vector component (c.g), inout struct member, inout array element of a local array, out array parameter, copy-in semantics when the same variable is passed twice
// pending: E0302 the WGSL written for the frag stage does not parse: cannot take the address of a vector component (an out argument that is a vector component, `half_(c.g, ...)`; an inout struct member `f(s.w)` panics with "Expression is not cached")
precision highp float;

struct State { vec3 color; float weight; };

uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

void swapAdd(inout vec2 p, float k) { p = p.yx + k; }
void half_(out float h, float x) { h = x * 0.5; }
void accumulate(inout State s, vec3 c) { s.color += c * s.weight; s.weight *= 0.5; }
void fill(out float w[3]) { w[0] = 0.1; w[1] = 0.2; w[2] = 0.3; }
float twice(float a, inout float b) { b = b * 2.0; return a + b; }   // a is a copy

void main() {
    vec3 v = vec3(v_uv, 0.25);
    swapAdd(v.zx, 0.1);                    // v.z = v.x + 0.1, v.x = 0.35
    vec3 c = texture(u_tex, v_uv).rgb * 0.5;
    half_(c.g, v_uv.y);
    State s = State(vec3(0.0), 1.0);
    accumulate(s, c);
    accumulate(s, vec3(0.2));
    float w[3];
    fill(w);
    float z = 0.2;
    float r = twice(z, z);                 // 0.2 + 0.4, z = 0.4
    vec3 outc = s.color + vec3(v.x, v.z, v.y) * 0.2 + vec3(w[0], w[1], w[2]) * 0.3 + vec3(r, z, 0.0) * 0.1;
    o_color = vec4(clamp(outc, 0.0, 1.0), 1.0);
}
