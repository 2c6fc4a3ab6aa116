// exercises: GLSL 1.10 gl_Color (with a computed alpha), gl_TexCoord[0] and [1], gl_FogFragCoord and a user varying in one fragment shader
#version 110

uniform sampler2D tex;

varying vec3 vTint;

void main()
{
    vec3 a = texture2D(tex, gl_TexCoord[0].st).rgb;
    vec3 b = texture2D(tex, gl_TexCoord[1].st).rgb;
    vec3 c = mix(a, b, 0.3) * gl_Color.rgb + vTint * 0.3;
    gl_FragColor = vec4(c * (0.5 + 0.5 * gl_Color.a) * (1.0 - 0.1 * gl_FogFragCoord), 1.0);
}
