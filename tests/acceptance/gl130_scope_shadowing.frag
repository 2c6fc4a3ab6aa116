// exercises: GLSL 1.30 scoping: a local shadowing a global and a parameter name in a nested block, variables declared in for-init and if-bodies, global const and non-const initialisers, a struct type declared inside a function, same-named fields in different structs
#version 130

const float scale = 0.5;
float gain = 1.2;

uniform vec3 tint;

in vec2 uv;
out vec4 fragColor;

float weight(float scale)
{
    {
        float scale = 0.25;                 // shadows the parameter
        gain = gain * 0.9 + scale;
    }
    return scale * gain;                    // the parameter again
}

void main()
{
    struct Sample { float value; vec2 at; };
    Sample s = Sample(uv.x, uv);
    vec3 c = vec3(0.0);
    for (int i = 0; i < 3; i++) {
        float scale = float(i) * 0.2;       // shadows the global const
        c[i] = scale + s.value * 0.3;
    }
    if (s.at.y > 0.0) {
        vec3 tint = vec3(0.2);              // shadows the uniform
        c += tint * weight(uv.y);
    }
    c *= scale + 0.5;
    fragColor = vec4(clamp(c * tint * 1.5 + 0.05, 0.0, 1.0), 1.0);
}
