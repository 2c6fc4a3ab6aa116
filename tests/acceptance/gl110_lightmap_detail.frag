// exercises: GLSL 1.10 multitexturing as the fixed-function combiners did it: base texture times a light map (modulate 2x), plus a tiled detail texture (add signed), three sampler2D units and two coordinate sets
#version 110

uniform sampler2D baseMap;
uniform sampler2D lightMap;
uniform sampler2D detailMap;
uniform float detailScale;

varying vec2 baseUV;
varying vec2 lightUV;

void main()
{
    vec3 base = texture2D(baseMap, baseUV).rgb;
    vec3 light = texture2D(lightMap, lightUV * 0.9 + 0.05).rgb;
    vec3 detail = texture2D(detailMap, baseUV * (2.0 + detailScale * 4.0)).rgb;
    vec3 c = base * light * 2.0;                  // GL_MODULATE with RGB_SCALE 2
    c += detail - 0.5;                             // GL_ADD_SIGNED
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
