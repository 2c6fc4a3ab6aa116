// exercises: GLSL 1.20 && and || short-circuit evaluation: the right operand (a call with a side effect on a global counter) runs only when the left operand does not decide the result, in if conditions and in a bool assignment, with the left operand from a varying
#version 120

varying vec2 uv;

float counter = 0.0;

bool bump(bool v)
{
    counter += 1.0;
    return v;
}

void main()
{
    bool left = uv.y > 0.5;
    float hits = 0.0;
    if (left || bump(false))        // bump runs where left is false
        hits += 0.25;
    if (left && bump(true))         // bump runs where left is true
        hits += 0.25;
    bool right = uv.x > 0.5;
    bool both = right && bump(true); // bump runs where right is true
    // counter is 1 + (right ? 1 : 0) on every pixel
    gl_FragColor = vec4(uv * 0.5 + hits * 0.5, counter * 0.25 + (both ? 0.1 : 0.0), 1.0);
}
