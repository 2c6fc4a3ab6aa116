// exercises: GLSL 4.40 layout qualifiers with literal values on every kind of declaration: location on inputs (0 and 3, leaving a gap) and on the output with index = 0, binding on two samplers (1 and 4), explicit uniform locations on loose uniforms (layout(location = 2) uniform float), several qualifiers in one layout list
#version 440 core

layout(location = 0) in vec2 uv;
layout(location = 3) in vec3 tint;
layout(location = 0, index = 0) out vec4 fragColor;
layout(binding = 1) uniform sampler2D baseMap;
layout(binding = 4) uniform sampler2D detailMap;
layout(location = 2) uniform float detailAmount;
layout(location = 5) uniform vec3 shadow;

void main()
{
    vec3 b = texture(baseMap, uv).rgb;
    vec3 d = texture(detailMap, uv * 4.0).rgb;
    vec3 col = mix(b, b * d * 2.0, detailAmount) * 0.7 + tint * 0.2 + shadow * 0.1;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
