// exercises: GLSL 1.10 texture2D on two generated coordinate sets gl_TexCoord[0] and gl_TexCoord[1]
// pending: partner of gl110_eye_plane_texgen.vert (E0300 Unknown variable: gl_EyePlaneS); compiles on its own
#version 110

uniform sampler2D tex;

void main()
{
    gl_FragColor = vec4(mix(texture2D(tex, gl_TexCoord[0].st).rgb, texture2D(tex, gl_TexCoord[1].st).rgb, 0.5), 1.0);
}
