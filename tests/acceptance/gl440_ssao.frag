// exercises: #version 440 core LearnOpenGL SSAO: a uniform vec3 samples[16] kernel, a tiled noise texture, a TBN from Gram-Schmidt, projection of each sample into screen space, a smooth range check, textureLod reads in a constant loop
#version 440 core
layout(binding = 0) uniform sampler2D gPosition;
layout(binding = 1) uniform sampler2D gNormal;
layout(binding = 2) uniform sampler2D texNoise;

uniform vec3 samples[16];
uniform mat4 projection;

in vec2 TexCoords;
out vec4 FragColor;

const int kernelSize = 16;
const float radius = 0.5;
const float bias = 0.025;

void main()
{
    vec3 fragPos = textureLod(gPosition, TexCoords, 0.0).xyz * 2.0 - vec3(1.0, 1.0, 3.0);
    vec3 normal = normalize(textureLod(gNormal, TexCoords, 0.0).rgb * 2.0 - 1.0 + vec3(0.0, 0.0, 1.5));
    vec3 randomVec = normalize(textureLod(texNoise, TexCoords * 4.0, 0.0).xyz * 2.0 - 1.0 + vec3(0.3, 0.0, 0.0));
    vec3 tangent = normalize(randomVec - normal * dot(randomVec, normal) + vec3(0.0, 0.01, 0.0));
    vec3 bitangent = cross(normal, tangent);
    mat3 TBN = mat3(tangent, bitangent, normal);

    float occlusion = 0.0;
    for (int i = 0; i < kernelSize; ++i) {
        vec3 s = TBN * (samples[i] * 2.0 - 1.0);
        s = fragPos + s * radius;
        vec4 offset = projection * vec4(s, 1.0);
        offset.xyz /= offset.w;
        offset.xy = offset.xy * 0.5 + 0.5;
        float sampleDepth = textureLod(gPosition, clamp(offset.xy, 0.0, 1.0), 0.0).z * 2.0 - 3.0;
        float rangeCheck = smoothstep(0.0, 1.0, radius / (abs(fragPos.z - sampleDepth) + 0.1));
        occlusion += smoothstep(-0.05, 0.05, sampleDepth - (s.z + bias)) * rangeCheck;
    }
    occlusion = 1.0 - occlusion / float(kernelSize);
    FragColor = vec4(vec3(occlusion), 1.0);
}
