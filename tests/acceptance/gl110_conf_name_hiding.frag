// exercises: GLSL 1.10 scopes and name hiding: a local hides a global of the same name, a nested block hides an outer local, a for-loop variable scoped to the loop, a function parameter hiding a global, a struct member sharing a variable's name, the outer value visible again after the inner block closes
#version 110

uniform float level;
varying vec2 uv;

float shade = 0.25;                 // global

struct S { float shade; };

float useParam(float shade)        // parameter hides the global
{
    return shade * 2.0;
}

void main()
{
    float outer = shade;            // the global: 0.25
    float shade = uv.x;             // hides the global from here on
    float inner = 0.0;
    {
        float shade = uv.y;         // hides the local
        inner = shade;
    }
    float back = shade;             // the local again: uv.x
    float sum = 0.0;
    for (int i = 0; i < 3; i++) {
        float shade = float(i) * 0.1;
        sum += shade;
    }
    int i = 2;                      // the loop's i is gone: a new one
    S s = S(level);
    vec3 col = vec3(back * 0.7 + outer * 0.4, inner * 0.7 + sum * 0.5, useParam(s.shade) * 0.3 + float(i) * 0.1);
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
