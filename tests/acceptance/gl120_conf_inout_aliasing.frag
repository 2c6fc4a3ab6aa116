// exercises: GLSL 1.20 parameter passing is copy-in/copy-out (the same variable is not passed to two outs: their copy-back order is undefined): two out parameters, an inout read before it is written, an out parameter starting undefined inside the callee and so always written, arguments evaluated left to right with side effects, an in parameter modified locally without touching the caller
#version 120

uniform float gain;
varying vec2 uv;

void twoOuts(out float a, out float b)
{
    a = 0.2;
    b = 0.7;
}

void accumulate(inout vec3 acc, in vec3 add, out float count)
{
    acc = acc * 0.5 + add;
    count = 1.0;
}

float consume(float x)
{
    x *= 3.0;                 // the caller's value stays
    return x;
}

float seq = 0.0;
float next(float v)
{
    seq = seq * 10.0 + v;     // records the call order
    return v;
}

float pair(float a, float b) { return a - b; }

void main()
{
    float u, v;
    twoOuts(u, v);
    vec3 acc = vec3(uv, gain);
    float n;
    accumulate(acc, vec3(0.1), n);
    float keep = uv.x;
    float tripled = consume(keep);
    float d = pair(next(1.0), next(2.0));   // seq == 12.0
    float order = (seq == 12.0) ? 1.0 : 0.0;
    vec3 col = vec3(acc.x * 0.8 + (v - 0.7) * 4.0 + (u - 0.2) * 2.0,
                    acc.y * 0.5 + keep * 0.3 + tripled * 0.05,
                    acc.z * 0.5 + n * 0.1 + (d + 1.0) * 0.2 + order * 0.2);
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
