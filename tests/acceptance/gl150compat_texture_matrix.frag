// exercises: #version 150 compatibility multitexturing: two samplers addressed by gl_TexCoord[0] and gl_TexCoord[1], modulate and add combiners as glTexEnv did, gl_Color, user `in` varying, gl_FragColor
#version 150 compatibility

uniform sampler2D baseMap;
uniform sampler2D lightMap;

in float height;

void main()
{
    vec4 base = texture(baseMap, gl_TexCoord[0].st);
    vec4 light = texture(lightMap, gl_TexCoord[1].st);
    vec3 c = base.rgb * (light.rgb * 0.8 + 0.2) * (0.5 + 0.5 * gl_Color.rgb);
    c += 0.1 * height;
    gl_FragColor = vec4(c, 1.0);
}
