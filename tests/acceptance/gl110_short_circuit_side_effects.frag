// exercises: GLSL 1.10 evaluation rules with side effects: && and || evaluate their right operand only when needed, ?: evaluates only the selected arm, functions that change a global counter, so a wrong evaluation shows as a different colour
#version 110

uniform float level;

varying vec2 uv;
varying vec3 color;

float calls = 0.0;

bool bump(bool result)
{
    calls += 1.0;
    return result;
}

float count(float v)
{
    calls += 10.0;
    return v;
}

void main()
{
    bool a = uv.x > 2.0 && bump(true);        // left false: bump not called
    bool b = uv.x < 2.0 || bump(false);       // left true: bump not called
    bool c = uv.x < 2.0 && bump(true);        // called once
    bool d = uv.x > 2.0 || bump(true);        // called once
    float e = level > 0.0 ? count(0.5) : count(0.25);   // only the first arm: +10
    // calls is now 12 whatever the inputs
    vec3 outColor = color * 0.7 + vec3(e * 0.2);
    outColor.r += 0.02 * calls - 0.2;         // 0.04 when right
    if (a || !b || !c || !d)
        outColor = vec3(1.0, 0.0, 1.0);       // wrong logic shows magenta
    gl_FragColor = vec4(clamp(outColor, 0.0, 1.0), 1.0);
}
