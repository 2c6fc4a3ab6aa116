// exercises: no #version line, 9-tap Gaussian blur with texture2D in a constant loop and a const float array-free weight formula (uniform control flow, no W0030), uniform vec2 direction
#ifdef GL_ES
precision mediump float;
#endif

uniform sampler2D image;
uniform vec2 direction; // texel step

varying vec2 texCoord;

void main()
{
    vec4 sum = vec4(0.0);
    float total = 0.0;
    for (int i = -4; i <= 4; i++) {
        float w = exp(-float(i * i) / 8.0);
        sum += w * texture2D(image, texCoord + float(i) * direction);
        total += w;
    }
    gl_FragColor = sum / total;
}
