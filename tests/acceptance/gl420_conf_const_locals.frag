// exercises: GLSL 4.20 const locals initialised from non-constant expressions (a varying, a uniform, a function result: const only forbids later writes from 4.20 on), const function parameters, a const global from a constant expression next to them
#version 420 core

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 fragColor;
uniform float strength;

const float BASE = 0.1;

float ramp(const float x)
{
    const float y = x * x;
    return y * (3.0 - 2.0 * x);
}

void main()
{
    const float a = uv.x;
    const vec2 b = uv.yx * strength;
    const float r = ramp(uv.y);
    fragColor = vec4(clamp(vec3(a, b.x + r * 0.3, b.y) * 0.8 + BASE, 0.0, 1.0), 1.0);
}
