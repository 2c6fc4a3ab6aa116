// exercises: #version 450 core signed-distance-field text: the distance from a texture channel, screen-space anti-aliasing width from fwidth() in uniform control flow, smoothstep edge, an outline and a soft drop shadow from a second lookup with textureOffset
#version 450 core
layout(binding = 0) uniform sampler2D glyphAtlas;
uniform vec3 textColor;
uniform vec3 outlineColor;

in vec2 vUv;
out vec4 FragColor;

void main()
{
    float dist = texture(glyphAtlas, vUv).r;
    float w = max(fwidth(dist), 0.02);
    float fill = smoothstep(0.5 - w, 0.5 + w, dist);
    float outline = smoothstep(0.35 - w, 0.35 + w, dist) - fill;
    float shadowDist = textureOffset(glyphAtlas, vUv, ivec2(-2, 2)).r;
    float shadow = smoothstep(0.2, 0.6, shadowDist) * 0.5;
    vec3 bg = mix(vec3(0.9), vec3(0.2), shadow);
    vec3 c = mix(bg, outlineColor, outline);
    c = mix(c, textColor + 0.1, fill);
    FragColor = vec4(c, 1.0);
}
