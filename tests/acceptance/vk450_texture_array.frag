// exercises: Vulkan GLSL 4.50 layered material textures: a separate texture2DArray combined with a sampler as sampler2DArray(tex, samp), layer index from a flat int input, layout(set, binding) and layout(location)
#version 450
layout(set = 1, binding = 0) uniform texture2DArray materialLayers;
layout(set = 1, binding = 1) uniform sampler materialSampler;

layout(location = 0) in vec2 inUV;
layout(location = 1) flat in int inLayer;
layout(location = 2) in vec3 inNormal;

layout(location = 0) out vec4 outColor;

void main() {
    vec4 c = texture(sampler2DArray(materialLayers, materialSampler), vec3(inUV, float(inLayer)));
    float light = 0.3 + 0.7 * max(normalize(inNormal).y, 0.0);
    outColor = vec4(c.rgb * light, c.a);
}
