#version 300 es
// exercises: ESSL 3.00 control flow inside loops: break inside a switch leaves only the switch, continue inside a switch goes to the loop's next iteration (running a for loop's increment), a while condition with a post-increment side effect, nested loops with continue in the inner one, return from inside a loop in a helper
// pending: E0218 a `switch` case of the frag stage falls through to the next (the case ends with `continue`, which leaves the switch)
precision highp float;
precision highp int;

uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

int firstAbove(float x) {
    for (int i = 0; i < 8; i++) {
        if (float(i) * 0.125 > x) return i;
    }
    return 8;
}

void main() {
    float a = 0.0, b = 0.0;
    int visited = 0;
    for (int i = 0; i < 6; i++) {
        switch (i % 3) {
            case 0:
                a += 0.1;
                break;              // leaves the switch, not the loop
            case 1:
                continue;           // next iteration; i++ still runs
            default:
                b += 0.1;
                break;
        }
        visited++;                  // runs for i % 3 == 0 or 2: 4 times
    }
    int n = 0;
    float w = 0.0;
    while (n++ < 4)                 // body runs 4 times, n ends at 5
        w += 0.05;
    float inner = 0.0;
    for (int y = 0; y < 3; y++)
        for (int x = 0; x < 3; x++) {
            if (x == y) continue;
            inner += 0.02;          // 6 times
        }
    int k = firstAbove(v_uv.x);
    vec3 tex = texture(u_tex, v_uv).rgb;
    vec3 c = tex * 0.5 + vec3(a, b, w) + vec3(float(visited) * 0.05, float(n) * 0.02, inner);
    c.r += float(k) * 0.02;
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
