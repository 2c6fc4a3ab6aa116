// exercises: GLSL 1.20 arrays as values: array constructors float[3](...) and vec2[3](...), whole-array assignment (a copy: writing the copy leaves the source), .length() on arrays, arrays as function parameters (copied in) and return types, const arrays indexed by a loop counter
#version 120

uniform sampler2D tex;
varying vec2 uv;

const float weights[3] = float[3](0.25, 0.5, 0.25);

float[3] scaled(float a[3], float k)
{
    for (int i = 0; i < a.length(); i++)
        a[i] *= k;
    return a;
}

void main()
{
    vec2 offs[3] = vec2[3](vec2(-0.02, 0.0), vec2(0.0, 0.0), vec2(0.02, 0.0));
    float w[3] = weights;          // copy of a const array
    float halved[3] = scaled(w, 0.5);
    w[1] = 0.4;                    // the source of halved is not touched
    float copy[3];
    copy = halved;
    copy[0] = 1.0;

    vec3 acc = vec3(0.0);
    for (int i = 0; i < offs.length(); i++)
        acc += texture2D(tex, uv + offs[i]).rgb * w[i];
    vec3 col = acc * 0.8 + vec3(halved[0], halved[1], halved[2]) * 0.4 + vec3(copy[0] * 0.1);
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
