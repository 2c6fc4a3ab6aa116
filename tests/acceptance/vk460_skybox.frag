// exercises: Vulkan GLSL 4.60 separate textureCube and sampler combined with samplerCube(tex, samp), layout(set = 1, binding = N), an exposure value from a set 0 uniform block, layout(location) in/out
#version 460
layout(set = 0, binding = 1) uniform Params {
    float exposure;
    float gamma;
} params;

layout(set = 1, binding = 0) uniform textureCube skyTex;
layout(set = 1, binding = 1) uniform sampler skySamp;

layout(location = 0) in vec3 inDirection;
layout(location = 0) out vec4 outColor;

void main() {
    vec3 hdr = texture(samplerCube(skyTex, skySamp), normalize(inDirection)).rgb;
    vec3 mapped = vec3(1.0) - exp(-hdr * params.exposure);
    outColor = vec4(pow(mapped, vec3(1.0 / params.gamma)), 1.0);
}
