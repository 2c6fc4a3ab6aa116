// exercises: #version 420 core int and uint members and a vec4 array in one std140 uniform block with layout(binding = 2) (no loose uniforms), an int used as a flag, dynamic indexing by an index computed from a varying: the block's vec4 array, a local vec3 array, a vector component (v[i]) and a matrix column (m[i])
#version 420 core
layout(std140, binding = 2) uniform Settings {
    int paletteShift;
    uint flags;
    float strength;
    uint frameIndex;
    int useTint;
    vec4 palette[4];
};
layout(binding = 0) uniform sampler2D baseMap;

in vec2 vUv;
out vec4 FragColor;

void main()
{
    int i = clamp(int(vUv.x * 4.0), 0, 3);
    int j = clamp(int(vUv.y * 3.0), 0, 2);
    vec3 local[3] = vec3[3](vec3(0.9, 0.3, 0.2), vec3(0.2, 0.8, 0.3), vec3(0.3, 0.4, 0.9));
    mat3 m = mat3(0.8, 0.1, 0.1, 0.1, 0.8, 0.1, 0.1, 0.1, 0.8);
    vec4 base = texture(baseMap, vUv);
    vec3 pal = palette[(i + paletteShift) % 4].rgb;
    float comp = base[j];
    vec3 column = m[j];
    vec3 c = base.rgb * 0.5 + local[j] * 0.2 + column * comp * 0.2;
    if (useTint != 0)
        c = mix(c, pal, 0.3 + strength * 0.1);
    float pulse = float((flags + frameIndex) % 4u) * 0.05;
    FragColor = vec4(c + pulse, 1.0);
}
