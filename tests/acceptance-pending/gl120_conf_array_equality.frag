// exercises: GLSL 1.20 arrays as values: array constructors float[3](...) and vec2[](...) with an implied size, whole-array assignment (a copy), array == and != comparisons, .length() on arrays, arrays as function parameters and return types, const arrays indexed by a loop counter
// pending: E0300 Can't resolve type: IncompatibleOperands("Equal(Array ...)") (== and != on arrays); also a local array sized by its initialiser, vec2 offs[] = vec2[](...), fails validation (Local variable has a type that can't be stored in a local variable)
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
    vec2 offs[] = vec2[](vec2(-0.02, 0.0), vec2(0.0, 0.0), vec2(0.02, 0.0));
    float w[3] = weights;          // copy of a const array
    w[1] = 0.5;                    // unchanged value: still equal
    float halved[3] = scaled(weights, 0.5);
    bool eq = (w == weights);
    bool ne = (halved != weights);

    vec3 acc = vec3(0.0);
    for (int i = 0; i < offs.length(); i++)
        acc += texture2D(tex, uv + offs[i]).rgb * w[i];
    acc += vec3(halved[0], halved[1], halved[2]);

    vec3 col = acc * 0.8;
    if (!(eq && ne))
        col = vec3(1.0, 0.0, 1.0);
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
