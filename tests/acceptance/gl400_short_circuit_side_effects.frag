// exercises: #version 400 core short-circuit evaluation of && and || whose right operand has side effects (an inout counter), a ternary that evaluates only one branch with ++ in each, a global variable written by a function, comma-free sequencing checked by colour
#version 400 core
uniform sampler2D baseMap;
uniform float threshold;

in vec2 vUv;
out vec4 FragColor;

int calls = 0;   // a non-const global written by functions

bool bump(inout int n, bool result)
{
    n += 1;
    calls += 1;
    return result;
}

void main()
{
    int n = 0;
    bool a = vUv.x > 2.0 && bump(n, true);          // right side skipped: n stays 0
    bool b = vUv.x < 2.0 || bump(n, false);         // right side skipped
    bool c = vUv.y < 2.0 && bump(n, vUv.y > 0.5);   // right side runs: n = 1
    int left = 0, right = 0;
    float pick = (threshold > 0.1) ? float(++left) : float(++right);   // only left increments
    vec3 base = texture(baseMap, vUv).rgb;
    vec3 flags = vec3(float(a), float(b), float(c)) * 0.2;
    vec3 counts = vec3(float(n), float(left - right), float(calls)) * 0.15;
    FragColor = vec4(base * 0.5 + flags + counts + pick * 0.05, 1.0);
}
