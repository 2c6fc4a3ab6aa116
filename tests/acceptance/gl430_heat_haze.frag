// exercises: #version 430 core screen-space distortion: a normal-map offset scaled by a uniform strength and faded by smoothstep at the screen edges, textureLod of the distorted coordinate, an explicit uniform location and layout(binding) samplers
#version 430 core
layout(binding = 0) uniform sampler2D sceneColor;
layout(binding = 1) uniform sampler2D distortionMap;
layout(location = 2) uniform float strength;
layout(location = 3) uniform vec2 scroll;

in vec2 vUv;
out vec4 FragColor;

void main()
{
    vec2 n = textureLod(distortionMap, vUv * 2.0 + scroll, 0.0).rg * 2.0 - 1.0;
    vec2 edge = smoothstep(vec2(0.0), vec2(0.15), vUv) * smoothstep(vec2(0.0), vec2(0.15), 1.0 - vUv);
    vec2 uv = vUv + n * strength * 0.03 * edge.x * edge.y;
    vec3 c = textureLod(sceneColor, uv, 0.0).rgb;
    FragColor = vec4(c, 1.0);
}
