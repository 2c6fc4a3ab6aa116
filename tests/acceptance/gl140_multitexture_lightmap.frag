// exercises: GLSL 1.40 multitexturing: a base map, a light map on a second coordinate set (scaled), a detail map tiled with modulate-2x, an alpha-blended decal layer, four sampler2D units
#version 140

uniform sampler2D baseMap;
uniform sampler2D lightMap;
uniform sampler2D detailMap;
uniform sampler2D decalMap;
uniform float detailTiling;

in vec2 uv0;
in vec2 uv1;
out vec4 fragColor;

void main()
{
    vec3 base = texture(baseMap, uv0).rgb;
    vec3 light = texture(lightMap, uv1 * 0.5 + 0.25).rgb;
    vec3 detail = texture(detailMap, uv0 * (2.0 + detailTiling * 4.0)).rgb;
    vec4 decal = texture(decalMap, uv0 * 1.5 - 0.25);
    vec3 c = base * light * 2.0 * 0.5;
    c *= detail * 2.0 * 0.6 + 0.4;
    c = mix(c, decal.rgb, decal.a * 0.5);
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
