// exercises: GLSL 1.20 four gl_TexCoord sets read as colours and a texture coordinate
#version 120

uniform sampler2D tex;

void main()
{
    vec3 t = texture2D(tex, gl_TexCoord[2].st * 0.5 + gl_TexCoord[2].pq * 0.5).rgb;
    vec3 c = 0.3 * gl_TexCoord[0].xyz + 0.2 * clamp(gl_TexCoord[1].xyz + vec3(0.0, 0.0, 0.6), 0.0, 1.0)
           + 0.2 * gl_TexCoord[3].xyz + 0.3 * t;
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
