// exercises: GLSL 1.20 four-unit multitexturing (base, lightmap, detail, splat mask) from gl_TexCoord[0..3], gl_Color in the fragment stage, texture2D
#version 120

uniform sampler2D baseMap;
uniform sampler2D lightMap;
uniform sampler2D detailMap;
uniform sampler2D maskMap;

void main()
{
    vec4 base = texture2D(baseMap, gl_TexCoord[0].st);
    vec3 light = texture2D(lightMap, gl_TexCoord[1].st).rgb;
    vec3 detail = texture2D(detailMap, gl_TexCoord[2].st).rgb * 2.0;
    float mask = texture2D(maskMap, gl_TexCoord[3].st).r;
    vec3 color = base.rgb * light * mix(vec3(1.0), detail, mask);
    gl_FragColor = vec4(color, base.a) * gl_Color;
}
