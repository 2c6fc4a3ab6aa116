// exercises: ES 1.00 global (non-uniform) variables with constant initialisers mutated by helper functions and read back in main, a function with side effects on a global called in a loop, globals of vec3/float/int/bool types, call order of helpers
#version 100
precision highp float;

uniform sampler2D u_tex;

varying vec2 v_uv;

vec3 g_accum = vec3(0.0);
float g_weight = 0.0;
int g_calls = 0;
bool g_touched = false;

void addSample(vec3 c, float w)
{
    g_accum += c * w;
    g_weight += w;
    g_calls++;
    g_touched = true;
}

void main()
{
    for (int i = 0; i < 3; i++) {
        float o = float(i - 1) * 0.01;
        addSample(texture2D(u_tex, v_uv + vec2(o, 0.0)).rgb, 1.0 + float(i));
    }
    addSample(vec3(v_uv, 0.5), 0.5);
    vec3 c = g_accum / g_weight;
    c *= g_touched ? 1.0 : 0.0;
    c.b += float(g_calls) * 0.05;     // 4 calls
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
