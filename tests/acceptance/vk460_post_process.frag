// exercises: Vulkan GLSL 4.60 full-screen post-processing (chromatic aberration, vignette, film grain) with separate texture2D/sampler objects, uniform block with an instance name, texture() on sampler2D(tex, samp) with offsets
#version 460
layout(set = 0, binding = 0) uniform PostParams {
    vec2 resolution;
    float time;
    float aberration;
    float vignette;
    float grain;
} post;

layout(set = 1, binding = 0) uniform texture2D sceneColor;
layout(set = 1, binding = 1) uniform sampler sceneSampler;

layout(location = 0) in vec2 inUV;
layout(location = 0) out vec4 outColor;

float hash(vec2 p) {
    return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453);
}

void main() {
    vec2 dir = inUV - 0.5;
    vec2 shift = dir * post.aberration / post.resolution.x;
    float r = texture(sampler2D(sceneColor, sceneSampler), inUV + shift).r;
    float g = texture(sampler2D(sceneColor, sceneSampler), inUV).g;
    float b = texture(sampler2D(sceneColor, sceneSampler), inUV - shift).b;
    vec3 c = vec3(r, g, b);
    c *= 1.0 - post.vignette * dot(dir, dir) * 2.0;
    c += (hash(inUV * post.resolution + post.time) - 0.5) * post.grain;
    outColor = vec4(c, 1.0);
}
