// exercises: GLSL 1.30 copy-out semantics when an out/inout argument is a global the callee also writes: the parameter's value is copied back on return and wins over the callee's direct write (g ends as the parameter's last value), copy-in of an `in` argument taken before the callee changes the global
#version 130

float g = 0.0;
vec3 accum = vec3(0.0);

void setBoth(out float x, float v)
{
    x = v;                                      // the parameter first
    g = 0.9;                                    // then the global directly
}

void bump(inout vec3 a)
{
    accum += vec3(0.5);                         // overwritten by the copy-back of a
    a += vec3(0.1, 0.2, 0.3);
}

float readOld(float before)
{
    g = 0.75;
    return before;                              // the value g had at the call
}

in vec2 uv;
out vec4 fragColor;

void main()
{
    setBoth(g, uv.x * 0.5);                     // g == uv.x * 0.5, not 0.9
    float first = g;
    accum = vec3(uv.y * 0.5);
    bump(accum);                                // accum == uv.y * 0.5 + (0.1, 0.2, 0.3)
    g = 0.2;
    float old = readOld(g);                     // 0.2
    vec3 c = vec3(first, accum.g, old + g * 0.2);
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
