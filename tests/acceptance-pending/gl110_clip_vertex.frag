// exercises: GLSL 1.10 gl_Color pass-through for the gl_ClipVertex vertex stage
// pending: partner of gl110_clip_vertex.vert (E0300 Unknown variable: gl_ClipVertex); compiles on its own
#version 110

void main()
{
    gl_FragColor = gl_Color;
}
