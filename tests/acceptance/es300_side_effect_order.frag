#version 300 es
// exercises: ESSL 3.00 side effects in control-flow expressions: a function call with an inout side effect as a while condition (evaluated before every iteration), as a for-loop increment, in an else-if condition (evaluated only when the first test fails), an index expression with a side effect in a compound assignment (evaluated once), post-increment inside an array index
precision highp float;
precision highp int;

uniform sampler2D u_tex;
uniform float u_threshold;   // 0.25..0.875, so the first test below is always true

in vec2 v_uv;
out vec4 o_color;

bool advance(inout int i) { i++; return i < 4; }
int nextStep(inout int calls, int i) { calls++; return i + 1; }
bool probe(inout int hits) { hits++; return true; }
int pick(inout int n) { n++; return 1; }

void main() {
    int i = 0;
    float acc = 0.0;
    while (advance(i))            // runs the body 3 times, i ends at 4
        acc += 0.1;
    int calls = 0;
    float acc2 = 0.0;
    for (int k = 0; k < 3; k = nextStep(calls, k))
        acc2 += 0.1;              // calls == 3
    int hits = 0;
    float branch = 0.0;
    if (u_threshold > 0.0)
        branch = 0.5;
    else if (probe(hits))         // never evaluated
        branch = 1.0;
    float arr[3] = float[3](0.0, 0.0, 0.0);
    int n = 0;
    arr[pick(n)] += 0.4;          // pick() runs once
    int j = 0;
    arr[j++] = 0.2;               // arr[0], j == 1
    arr[j++] += 0.1;              // arr[1], j == 2
    vec3 tex = texture(u_tex, v_uv).rgb;
    vec3 c = tex * 0.4 + vec3(acc, acc2, branch) * 0.5;
    c += vec3(float(i) * 0.02, float(calls) * 0.05, float(hits) * 0.3);
    c += vec3(arr[0], arr[1], arr[2]) * 0.3 + vec3(float(n) * 0.05, float(j) * 0.05, 0.0);
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
