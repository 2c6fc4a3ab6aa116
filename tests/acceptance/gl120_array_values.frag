// exercises: GLSL 1.20 arrays as values: a function returning float[5], array parameters, array assignment (a copy), .length() on arrays and in loop bounds, an array constructor with the size left out (float[](...))
#version 120

uniform sampler2D image;
uniform vec2 direction;

varying vec2 uv;

float[5] gaussian()
{
    return float[](0.0625, 0.25, 0.375, 0.25, 0.0625);
}

float total(float w[5])
{
    float s = 0.0;
    for (int i = 0; i < w.length(); i++)
        s += w[i];
    return s;
}

void main()
{
    float weights[5] = gaussian();
    float copy[5];
    copy = weights;                           // whole-array assignment
    copy[2] = 0.5;                            // changes the copy only
    vec2 stepUv = (direction - 0.5) * 0.03;
    vec3 c = vec3(0.0);
    for (int i = 0; i < weights.length(); i++)
        c += weights[i] * texture2D(image, uv + float(i - 2) * stepUv).rgb;
    c /= total(weights);
    if (copy[2] != weights[2])                // the copy is its own storage
        c *= 0.95;
    gl_FragColor = vec4(c, 1.0);
}
