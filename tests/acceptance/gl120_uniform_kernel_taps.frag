// exercises: GLSL 1.20 uniform float and vec2 arrays (a blur kernel and its offsets, uploaded with glUniform1fv/2fv), a loop bounded by the array's declared size (a const int), normalising by the weight sum
#version 120

uniform sampler2D source;
const int TAPS = 5;
uniform float kernel[TAPS];
uniform vec2 offsets[TAPS];

varying vec2 uv;

void main()
{
    vec3 c = vec3(0.0);
    float total = 0.0;
    for (int i = 0; i < TAPS; i++) {
        c += kernel[i] * texture2D(source, uv + (offsets[i] - 0.5) * 0.04).rgb;
        total += kernel[i];
    }
    gl_FragColor = vec4(c / total, 1.0);
}
