// exercises: #version 420 core triplanar texture mapping: blend weights from pow(abs(normal), k) normalised by their sum, three planar projections of the same sampler, layout(binding) samplers
#version 420 core
layout(binding = 0) uniform sampler2D rockMap;
layout(binding = 1) uniform sampler2D grassMap;
uniform float tiling;

in vec3 vWorldPos;
in vec3 vNormal;
out vec4 FragColor;

void main()
{
    vec3 n = normalize(vNormal - 0.5 + vec3(0.0, 0.0, 0.3));
    vec3 w = pow(abs(n), vec3(4.0));
    w /= (w.x + w.y + w.z);
    float s = 1.0 + tiling * 2.0;
    vec3 x = texture(rockMap, vWorldPos.zy * s).rgb;
    vec3 y = texture(grassMap, vWorldPos.xz * s).rgb;
    vec3 z = texture(rockMap, vWorldPos.xy * s).rgb;
    FragColor = vec4(x * w.x + y * w.y + z * w.z, 1.0);
}
