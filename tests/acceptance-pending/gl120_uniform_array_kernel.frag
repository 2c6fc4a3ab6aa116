// exercises: GLSL 1.20 uniform float and vec2 arrays (a blur kernel and its offsets, uploaded with glUniform1fv/2fv), loops bounded by the array length, normalising by the weight sum
// pending: E0211 .length() on a uniform array (a compile-time constant in GLSL 1.20) is refused: the uniform array `kernel` can only be used element by element here
#version 120

uniform sampler2D source;
uniform float kernel[5];
uniform vec2 offsets[5];

varying vec2 uv;

void main()
{
    vec3 c = vec3(0.0);
    float total = 0.0;
    for (int i = 0; i < kernel.length(); i++) {
        c += kernel[i] * texture2D(source, uv + (offsets[i] - 0.5) * 0.04).rgb;
        total += kernel[i];
    }
    gl_FragColor = vec4(c / total, 1.0);
}
