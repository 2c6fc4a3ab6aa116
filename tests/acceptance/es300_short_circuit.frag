#version 300 es
// exercises: ESSL 3.00 evaluation rules: && and || short-circuit (the right operand, a function with an inout side effect, runs only when needed, also after a constant or uniform left operand), ?: evaluates only the selected operand, comma-free sequencing of side effects in a condition, pre-increment inside a condition
precision highp float;
precision highp int;

uniform sampler2D u_tex;
uniform bool u_flag;       // true

in vec2 v_uv;
out vec4 o_color;

bool bump(inout int counter, bool result) {
    counter++;
    return result;
}

float count(inout float n) {
    n += 1.0;
    return n;
}

void main() {
    int calls = 0;
    bool left = v_uv.x > 0.5;
    bool a = left && bump(calls, true);          // bump runs only on the right half
    bool b = left || bump(calls, false);         // bump runs only on the left half
    bool c = false && bump(calls, true);         // never runs
    bool d = true || bump(calls, true);          // never runs
    bool e = u_flag || bump(calls, true);        // never runs while u_flag is true
    float n = 0.0;
    float sel = v_uv.y > 0.5 ? count(n) : count(n) * 2.0;   // exactly one count()
    int k = 0;
    if (++k == 1 && calls >= 1) k += 10;
    vec3 tex = texture(u_tex, v_uv).rgb;
    vec3 col = tex * 0.5;
    col.r += 0.2 * float(calls);                 // 1 everywhere
    col.g += 0.2 * n + 0.05 * sel;               // n == 1
    col.b += 0.1 * float(a) + 0.1 * float(b) + 0.3 * float(c) + 0.02 * float(d) + 0.02 * float(e) + 0.01 * float(k);
    o_color = vec4(clamp(col, 0.0, 1.0), 1.0);
}
