// exercises: GLSL 1.20 ?: evaluates only the selected operand (a function with a side effect in each operand runs once), a compound assignment as an operand (n += 0.5 only where selected), nested ternaries on vectors, ternary results as function arguments
#version 120

uniform float threshold;
varying vec2 uv;

float counter = 0.0;

float bump(float v)
{
    counter += 1.0;
    return v;
}

void main()
{
    float hits = 0.0;
    // only one of the two bump() calls runs
    float a = uv.x > threshold ? bump(uv.y) : bump(1.0 - uv.y);
    hits += clamp(uv.y > 0.5 ? bump(0.25) : bump(0.5), 0.0, 1.0);
    // a side effect inside the selected operand only
    float n = 0.0;
    float b = (uv.x + uv.y > 1.0) ? (n += 0.5) : (n -= 0.25);
    vec3 pick = uv.x < 0.5 ? vec3(uv, 0.2) : (uv.y < 0.5 ? vec3(0.2, uv) : vec3(uv.y, 0.3, uv.x));
    // counter is 2 everywhere: one bump per ?:
    gl_FragColor = vec4(pick * 0.6 + vec3(a * 0.2, hits, counter * 0.1 + b * 0.1 + n * 0.1), 1.0);
}
