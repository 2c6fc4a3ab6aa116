// exercises: GLSL 4.00 implicit conversions: int -> uint (4.00), int -> float and uint -> float in arithmetic, assignment and function arguments, ivec3 -> vec3 and uvec2 -> vec2, overload resolution taking an exact uint match and an ivec2 -> vec2 conversion where only one overload fits, the ternary operator's int and float operands converted to a common type
#version 400 core

uniform int steps;
in vec2 uv;
out vec4 fragColor;

float scaleOf(float x) { return x * 0.1; }
float pick(uint x) { return float(x) * 0.05; }
float pick(vec2 v) { return v.x + v.y; }

void main()
{
    uint u = steps;                         // int -> uint
    uint w = 3;                             // literal int -> uint
    float f = steps;                        // int -> float
    float g = u + 0.5;                      // uint -> float
    vec3 v = ivec3(1, 2, 3);                // ivec3 -> vec3
    vec2 uvq = uvec2(uv * 4.0) + uv;        // uvec2 -> vec2
    float h = scaleOf(steps);               // int argument to a float parameter
    float k = pick(w) + pick(ivec2(1, 0));  // uint overload; ivec2 -> vec2 overload
    float t = uv.x > 0.5 ? 1 : 0.25;        // int operand converted to float
    vec3 col = vec3(0.1) + vec3(f * 0.1, g * 0.1, h) + v * 0.05 + vec3(uvq * 0.1, k * 0.2) + vec3(t * 0.2);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
