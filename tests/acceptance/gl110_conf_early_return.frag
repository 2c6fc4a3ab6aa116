// exercises: GLSL 1.10 early return from functions: several returns in one non-void function (guard clauses on a varying), return from inside a loop, return from a void function before its end, code after a return in a branch, texture lookups kept outside the branches so derivatives stay in uniform control flow
#version 110

uniform sampler2D tex;
varying vec2 uv;

vec3 classify(float x)
{
    if (x < 0.25)
        return vec3(0.9, 0.2, 0.2);
    if (x < 0.5)
        return vec3(0.2, 0.8, 0.3);
    if (x < 0.75)
        return vec3(0.2, 0.3, 0.9);
    return vec3(0.8, 0.8, 0.2);
}

float firstAbove(float v)
{
    for (int i = 0; i < 8; i++) {
        float edge = float(i) / 8.0;
        if (edge > v)
            return edge;
    }
    return 1.0;
}

vec3 result = vec3(0.0);

void tint(vec3 t, float k)
{
    if (k <= 0.0)
        return;               // void early return
    result = mix(result, t, k);
}

void main()
{
    vec4 texel = texture2D(tex, uv);
    result = texel.rgb * 0.6;
    tint(classify(uv.x), 0.4);
    tint(vec3(1.0), uv.y - 0.6);    // no-op where uv.y <= 0.6
    result += vec3(firstAbove(uv.y) * 0.2);
    gl_FragColor = vec4(clamp(result, 0.0, 1.0), 1.0);
}
