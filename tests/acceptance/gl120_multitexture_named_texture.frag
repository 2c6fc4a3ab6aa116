// exercises: multitexturing (base * lightmap), uniform named `texture` (legal in desktop 1.20), texture2D(texture, uv), two texcoord sets
#version 120

uniform sampler2D texture;
uniform sampler2D lightmap;
uniform float lightmapIntensity;

varying vec2 texCoord0;
varying vec2 texCoord1;

void main()
{
    vec4 base = texture2D(texture, texCoord0);
    vec3 light = texture2D(lightmap, texCoord1).rgb * lightmapIntensity;
    gl_FragColor = vec4(base.rgb * light, base.a);
}
