// exercises: texture() and dFdx in control flow that depends on a varying or a texture read (W0030; effectc writes diagnostic(off, derivative_uniformity)), ternary with texture, loop bounded by a texture value
#version 330 core
in vec2 vUv;
in float vHeight;
out vec4 fragColor;

uniform sampler2D grass;
uniform sampler2D rock;
uniform sampler2D mask;

vec4 layer(float h) {
    if (h > 0.5) {
        return texture(rock, vUv);
    }
    return texture(grass, vUv);
}

void main() {
    vec4 c = layer(vHeight);
    float m = texture(mask, vUv).r;
    int steps = int(m * 8.0);
    for (int i = 0; i < steps; i++) {
        c += 0.02 * texture(grass, vUv * float(i + 1));
    }
    vec4 edge = m > 0.5 ? texture(rock, vUv * 2.0) : vec4(0.0);
    if (vUv.x > 0.5) {
        c.a = fwidth(vHeight);
    }
    fragColor = c + edge;
}
