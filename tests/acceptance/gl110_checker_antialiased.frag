// exercises: GLSL 1.10 procedural checkerboard with an analytic filter: a triangle-wave integral in place of a hard mod() test, sign, abs, floor, fract, clamp
#version 110

uniform vec3 colorA;
uniform vec3 colorB;
uniform float frequency;

varying vec2 uv;

// integral of a square wave, for box-filtered checks of width w
vec2 tri(vec2 x)
{
    vec2 h = fract(x * 0.5) - 0.5;
    return 1.0 - 2.0 * abs(h);
}

void main()
{
    vec2 p = uv * (4.0 + frequency * 4.0);
    vec2 w = vec2(0.35);
    vec2 i = (tri(p + 0.5 * w) - tri(p - 0.5 * w)) / w;
    float checker = 0.5 - 0.5 * i.x * i.y;
    checker = clamp(checker, 0.0, 1.0);
    gl_FragColor = vec4(mix(colorA, colorB, checker), 1.0);
}
