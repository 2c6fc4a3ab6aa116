// exercises: GLSL 1.20 gl_TexCoord[4..7] in a fragment shader, two texture units sampled on sets 4 and 5, sets 6 and 7 as a colour
#version 120

uniform sampler2D layerA;
uniform sampler2D layerB;

void main()
{
    vec3 a = texture2D(layerA, gl_TexCoord[4].st).rgb;
    vec3 b = texture2D(layerB, gl_TexCoord[5].st).rgb;
    vec3 c = vec3(gl_TexCoord[6].s, gl_TexCoord[7].s, gl_TexCoord[6].p);
    gl_FragColor = vec4(mix(a, b, 0.4) * (0.6 + 0.4 * c), 1.0);
}
