#version 150
// ---------------------------------------------------------------------------
// light_map.frag -- base colour times stored light.
//
// Classic light mapping (Quake's, and GL_MODULATE across two texture units):
// the lighting was computed ahead of time (here: baked by the scene's
// Rendered(LightMap(...)) pass) and stored in a texture; drawing costs one
// more lookup and a multiply, whatever the number of lights. The light map
// holds linear light clamped to 1, so a fully lit texel shows the base colour.
// ---------------------------------------------------------------------------

in vec2 uv;
in vec2 lightUv;

uniform sampler2D baseMap;
uniform sampler2D lightMap;

out vec4 fragColor;

void main()
{
    vec4 base = texture(baseMap, uv);
    vec3 light = texture(lightMap, lightUv).rgb;
    fragColor = vec4(base.rgb * light, base.a);
}
