#version 300 es
// exercises: ESSL 3.00 SSAO with a uniform vec3 kernel array sized by a const int, texture() inside a constant loop (uniform control flow, no W0030), a noise texture tiled with textureSize, mat3 TBN from Gram-Schmidt
precision highp float;

const int KERNEL_SIZE = 16;

uniform sampler2D u_position;
uniform sampler2D u_normal;
uniform sampler2D u_noise;
uniform vec3 u_samples[KERNEL_SIZE];
uniform mat4 u_projection;
uniform float u_radius;

in vec2 v_uv;
out float o_occlusion;

void main() {
    vec2 noiseScale = vec2(textureSize(u_position, 0)) / vec2(textureSize(u_noise, 0));
    vec3 fragPos = texture(u_position, v_uv).xyz;
    vec3 normal = normalize(texture(u_normal, v_uv).rgb);
    vec3 randomVec = normalize(texture(u_noise, v_uv * noiseScale).xyz);
    vec3 tangent = normalize(randomVec - normal * dot(randomVec, normal));
    vec3 bitangent = cross(normal, tangent);
    mat3 TBN = mat3(tangent, bitangent, normal);

    float occlusion = 0.0;
    for (int i = 0; i < KERNEL_SIZE; ++i) {
        vec3 samplePos = fragPos + TBN * u_samples[i] * u_radius;
        vec4 offset = u_projection * vec4(samplePos, 1.0);
        offset.xyz = offset.xyz / offset.w * 0.5 + 0.5;
        float sampleDepth = texture(u_position, offset.xy).z;
        float rangeCheck = smoothstep(0.0, 1.0, u_radius / abs(fragPos.z - sampleDepth));
        occlusion += (sampleDepth >= samplePos.z + 0.025 ? 1.0 : 0.0) * rangeCheck;
    }
    o_occlusion = 1.0 - occlusion / float(KERNEL_SIZE);
}
