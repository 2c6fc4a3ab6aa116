// exercises: texture() inside control flow that is uniform (uniform branch, constant and uniform-count loops, switch on a uniform, helper called with uniform arguments, discard before sampling): no W0030
#version 330 core
in vec2 vUv;
out vec4 fragColor;

uniform sampler2D image;
uniform bool useDetail;
uniform int taps;
uniform int mode;
uniform float scale;

vec4 detail(float s) {
    if (s > 1.0) {
        return texture(image, vUv * s);
    }
    return vec4(0.0);
}

void main() {
    vec4 c = texture(image, vUv);
    if (c.a < 0.1)
        discard;
    if (useDetail) {
        c *= texture(image, vUv * 4.0);
    }
    for (int i = 0; i < 4; i++) {
        c += 0.05 * texture(image, vUv + vec2(float(i) * 0.01, 0.0));
    }
    float k = scale * 2.0;
    for (int i = 0; i < taps; ++i) {
        if (i > 8) break;
        c += 0.01 * texture(image, vUv - vec2(0.0, float(i) * 0.01));
    }
    switch (mode) {
    case 0:
        c.rgb = texture(image, vUv.yx).rgb;
        break;
    default:
        break;
    }
    c += detail(k);
    fragColor = c;
}
