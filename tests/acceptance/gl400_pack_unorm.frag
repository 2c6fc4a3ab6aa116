// exercises: #version 400 core packUnorm4x8/unpackUnorm4x8, packSnorm4x8/unpackSnorm4x8, packUnorm2x16/unpackUnorm2x16 round trips, uint bit masks and shifts on the packed word (colour posterisation), normal encoding in snorm
#version 400 core
uniform sampler2D diffuseMap;
uniform vec3 lightDir;

in vec2 TexCoords;
in vec3 Normal;
out vec4 FragColor;

void main()
{
    vec4 albedo = vec4(texture(diffuseMap, TexCoords).rgb, 1.0);
    uint word = packUnorm4x8(albedo);
    vec4 stored = unpackUnorm4x8(word);                     // 8-bit quantised copy
    vec4 poster = unpackUnorm4x8((word >> 3) << 3);          // 5 bits per channel

    vec3 n = normalize(Normal * 2.0 - 1.0 + vec3(0.0, 0.0, 0.5));
    vec3 nq = unpackSnorm4x8(packSnorm4x8(vec4(n, 0.0))).xyz;
    vec2 uvq = unpackUnorm2x16(packUnorm2x16(TexCoords));

    vec3 l = normalize(lightDir + vec3(0.2, 0.3, 1.0));
    float diff = max(dot(nq, l), 0.0) * 0.7 + 0.3;
    vec3 color = mix(stored.rgb, poster.rgb, 0.3) * diff;
    FragColor = vec4(color * (0.8 + 0.2 * uvq.x), 1.0);
}
