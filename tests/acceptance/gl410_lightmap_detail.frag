// exercises: #version 410 core multitexturing: a base map, a baked light map on a second coordinate set, a tiled detail texture combined with the classic 2x modulate, layout(location) inputs (partner stage matches locations)
#version 410 core
uniform sampler2D baseMap;
uniform sampler2D lightMap;
uniform sampler2D detailMap;
uniform float detailScale;

layout(location = 0) in vec2 vUvBase;
layout(location = 1) in vec2 vUvLight;
layout(location = 0) out vec4 FragColor;

void main()
{
    vec3 base = texture(baseMap, vUvBase).rgb;
    vec3 light = texture(lightMap, vUvLight).rgb;
    vec3 detail = texture(detailMap, vUvBase * (2.0 + detailScale * 4.0)).rgb;
    vec3 c = base * light * 2.0;
    c *= detail * 2.0 * 0.5 + 0.5;
    FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
