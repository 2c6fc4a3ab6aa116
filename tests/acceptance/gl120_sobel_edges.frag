// exercises: GLSL 1.20 Sobel edge detection on a full-screen quad: nine texture2D taps at constant offsets scaled by a texel-size uniform, const float arrays for the kernels, luminance, gradient magnitude
#version 120

uniform sampler2D image;
uniform vec2 texelSize;

varying vec2 uv;

const float KX[9] = float[9](-1.0, 0.0, 1.0, -2.0, 0.0, 2.0, -1.0, 0.0, 1.0);
const float KY[9] = float[9](-1.0, -2.0, -1.0, 0.0, 0.0, 0.0, 1.0, 2.0, 1.0);

float luminance(vec3 c) { return dot(c, vec3(0.2126, 0.7152, 0.0722)); }

void main()
{
    vec2 step = texelSize * 0.02;
    float gx = 0.0;
    float gy = 0.0;
    for (int i = 0; i < 9; i++) {
        vec2 offset = vec2(float(i - (i / 3) * 3 - 1), float(i / 3 - 1)) * step;
        float l = luminance(texture2D(image, uv + offset).rgb);
        gx += KX[i] * l;
        gy += KY[i] * l;
    }
    float edge = clamp(length(vec2(gx, gy)) * 2.0, 0.0, 1.0);
    vec3 base = texture2D(image, uv).rgb;
    gl_FragColor = vec4(mix(base * 0.8, vec3(0.05), edge), 1.0);
}
