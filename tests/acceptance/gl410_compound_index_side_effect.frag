// exercises: #version 410 core a compound assignment whose array index has a side effect (weights[k++] += w: the index is evaluated once, k advances by one), a small local histogram of texture luminance filled in a constant loop, the histogram drawn as bars
#version 410 core
uniform sampler2D image;

in vec2 vUv;
out vec4 FragColor;

void main()
{
    float weights[4] = float[4](0.0, 0.0, 0.0, 0.0);
    int k = 0;
    for (int t = 0; t < 4; ++t) {
        float l = dot(textureLod(image, vec2(vUv.x, (float(t) + 0.5) / 4.0), 0.0).rgb, vec3(0.333));
        weights[k++] += l;                        // one slot per tap
    }
    int bar = clamp(int(vUv.y * 4.0), 0, 3);
    float h = weights[bar];
    float filled = smoothstep(h - 0.02, h + 0.02, vUv.x);
    FragColor = vec4(mix(vec3(0.9, 0.5, 0.2), vec3(0.1, 0.2, 0.4), filled) + float(k) * 0.02, 1.0);
}
