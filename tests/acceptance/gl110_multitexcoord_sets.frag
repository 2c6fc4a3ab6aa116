// exercises: GLSL 1.10 reading gl_TexCoord[0..3] in a fragment shader: a base map, a tiled detail map and a light map on different coordinate sets, a coordinate-based tint from set 3
#version 110

uniform sampler2D baseMap;
uniform sampler2D detailMap;
uniform sampler2D lightMap;

void main()
{
    vec3 base = texture2D(baseMap, gl_TexCoord[0].st).rgb;
    vec3 detail = texture2D(detailMap, gl_TexCoord[1].st).rgb;
    vec3 light = texture2D(lightMap, gl_TexCoord[2].st).rgb;
    vec3 tint = vec3(gl_TexCoord[3].st, gl_TexCoord[3].p);
    gl_FragColor = vec4(base * (0.5 + light) * (0.75 + 0.5 * detail) * (0.6 + 0.4 * tint) * 0.6, 1.0);
}
