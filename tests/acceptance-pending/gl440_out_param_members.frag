// exercises: #version 440 core out and inout arguments that are not plain variables: a struct member (split(x, s.lo, s.hi)), a matrix column (scaleColumn(m[1])), as GLSL's copy-in/copy-out allows for any l-value
// pending: E0901 an out/inout argument bound to a struct member or a matrix column makes naga panic: internal error: entered unreachable code: Expression [N] is not cached!
#version 440 core
layout(binding = 0) uniform sampler2D baseMap;

in vec2 vUv;
out vec4 FragColor;

struct Range {
    float lo;
    float hi;
};

void split(float x, out float lo, out float hi)
{
    lo = x * 0.25;
    hi = x * 0.75;
}

void scaleColumn(inout vec3 column)
{
    column *= 0.5;
}

void main()
{
    Range r;
    split(vUv.x, r.lo, r.hi);
    mat3 m = mat3(1.0);
    scaleColumn(m[1]);
    vec3 c = m * texture(baseMap, vUv).rgb;
    FragColor = vec4(c + vec3(r.lo, r.hi, 0.0) * 0.3, 1.0);
}
