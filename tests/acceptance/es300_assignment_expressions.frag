#version 300 es
// exercises: ESSL 3.00 assignments used as expressions: chained a = b = c, an assignment inside an if condition, ++/-- on a vector component, on a matrix element and on a struct member in an array, pre-increment as an operand (++x * 2.0), post-decrement in a return, compound assignment as a value (y = (x += 1.0))
precision highp float;
precision highp int;

struct Counter { int n; float f; };

uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

float take(inout float x) { return x--; }

void main() {
    float a, b, c;
    a = b = c = 0.25;
    float lum = dot(texture(u_tex, v_uv).rgb, vec3(0.333));
    float t;
    float lit = 0.0;
    if ((t = lum * 2.0) > 0.0) lit = t * 0.5;
    vec3 v = vec3(0.1);
    v.y++;                              // 1.1
    v.z--;                              // -0.9
    mat2 m = mat2(0.0);
    m[1][0]++;                          // 1
    Counter cs[2];
    cs[0] = Counter(0, 0.0);
    cs[1] = Counter(5, 0.5);
    cs[1].n++;                          // 6
    cs[0].f += 0.5;
    float x = 0.5;
    float y = ++x * 2.0;                // x = 1.5, y = 3
    float z = (x += 1.0);               // x = z = 2.5
    float w = 0.75;
    float old = take(w);                // old = 0.75, w = -0.25
    vec3 col = vec3(a + b + c, lit, 0.0) * 0.5;
    col += 0.1 * vec3(v.y, -v.z, m[1][0]) + 0.05 * vec3(float(cs[1].n), cs[0].f * 4.0, y);
    col += 0.05 * vec3(z, old * 4.0, -w * 4.0);
    o_color = vec4(clamp(col, 0.0, 1.0), 1.0);
}
