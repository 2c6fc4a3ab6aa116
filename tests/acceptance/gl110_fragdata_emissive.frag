// exercises: gl_FragData[0] as the only colour output (instead of gl_FragColor), emissive map + uniform float glow, #version 110
#version 110

uniform sampler2D baseMap;
uniform sampler2D emissiveMap;
uniform float glowStrength;

varying vec2 vTexCoord;
varying float vLight;

void main()
{
    vec3 base = texture2D(baseMap, vTexCoord).rgb * vLight;
    vec3 glow = texture2D(emissiveMap, vTexCoord).rgb * glowStrength;
    gl_FragData[0] = vec4(base + glow, 1.0);
}
