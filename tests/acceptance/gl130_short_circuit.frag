// exercises: GLSL 1.30 evaluation with side effects: && and || short-circuit (the right operand's ++ runs only when needed), ?: evaluating only the chosen operand, a function with a global side effect called in a condition, sequencing in a for loop's condition
#version 130

int calls = 0;

bool touch(bool result)
{
    calls++;
    return result;
}

in vec2 uv;
out vec4 fragColor;

void main()
{
    int a = 0, b = 0, t = 0;
    bool left = uv.x > 0.5;
    if (left || (b++ > 100))                    // b++ only on the right half
        a += 1;
    if (left && (t++ >= 0))                     // t++ only on the left half
        a += 2;
    int pick = 0;
    float sel = uv.y > 0.5 ? float(++pick) : float(pick += 3);
    bool x = touch(uv.y > 0.3) && touch(uv.x > 0.3);
    int loops = 0;
    for (int i = 0; touch(i < 2); i++)
        loops++;
    vec3 col = vec3(float(a) / 3.0, float(b + t) * 0.4, sel * 0.2)
             + vec3(float(calls) * 0.05, float(loops) * 0.05, x ? 0.1 : 0.0);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
