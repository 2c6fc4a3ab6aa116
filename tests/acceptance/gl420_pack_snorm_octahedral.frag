// exercises: #version 420 core packSnorm2x16/unpackSnorm2x16 (an octahedral-encoded normal stored in one uint), packUnorm2x16 of the HDR colour's tone-mapped red/green, sign selection with ternaries, abs(), layout(binding = 0) sampler
#version 420 core
layout(binding = 0) uniform sampler2D hdrScene;
uniform float exposure;

in vec2 uv;
in vec3 normal;
out vec4 fragColor;

vec2 octEncode(vec3 n)
{
    n /= abs(n.x) + abs(n.y) + abs(n.z);
    vec2 wrapped = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
    return n.z >= 0.0 ? n.xy : wrapped;
}

vec3 octDecode(vec2 e)
{
    vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    float t = max(-n.z, 0.0);
    n.xy += vec2(n.x >= 0.0 ? -t : t, n.y >= 0.0 ? -t : t);
    return normalize(n);
}

void main()
{
    vec3 hdr = texture(hdrScene, uv).rgb * 4.0;
    vec3 ldr = hdr / (1.0 + hdr);
    uint packedColor = packUnorm2x16(ldr.rg);
    vec3 restored = vec3(unpackUnorm2x16(packedColor), ldr.b);
    restored = restored / max(1.0 - restored, vec3(0.01));

    vec3 n = normalize(normal - 0.5 + vec3(0.0, 0.0, 0.6));
    uint packedNormal = packSnorm2x16(octEncode(n));
    vec3 nd = octDecode(unpackSnorm2x16(packedNormal));

    vec3 mapped = vec3(1.0) - exp(-restored * exposure);
    float shade = 0.5 + 0.5 * nd.z;
    fragColor = vec4(mapped * shade, 1.0);
}
