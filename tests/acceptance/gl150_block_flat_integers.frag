// exercises: GLSL 1.50 input interface block with flat ivec2/uint members driving integer logic (bit tests on the layer mask, a switch on the material id), centroid uv, texture()
#version 150

uniform sampler2D baseMap;

in Surface {
    flat ivec2 material;
    flat uint layers;
    centroid vec2 uv;
    smooth vec3 normal;
} fs;

out vec4 fragColor;

void main()
{
    vec3 c = texture(baseMap, fs.uv).rgb;
    switch (fs.material.x) {
    case 1: c *= vec3(1.0, 0.8, 0.8); break;
    case 2: c *= vec3(0.8, 1.0, 0.8); break;
    default: c *= vec3(0.8, 0.8, 1.0); break;
    }
    if ((fs.layers & 4u) != 0u)
        c += 0.05 * float(fs.material.y);
    float d = max(dot(normalize(fs.normal), normalize(vec3(0.3, 0.4, 0.9))), 0.0);
    fragColor = vec4(clamp(c * (0.3 + 0.7 * d), 0.0, 1.0), 1.0);
}
