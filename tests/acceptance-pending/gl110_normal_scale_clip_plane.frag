// exercises: GLSL 1.10 gl_Color pass-through for a vertex stage that reads gl_NormalScale, gl_ClipPlane and gl_TextureEnvColor
// pending: partner of gl110_normal_scale_clip_plane.vert (E0300 Unknown variable: gl_NormalScale); compiles on its own
#version 110

void main()
{
    gl_FragColor = gl_Color;
}
