// exercises: GLSL 1.10 gl_NormalScale (GL_RESCALE_NORMAL), gl_ClipPlane[0] distance, gl_TextureEnvColor[0], gl_MaxClipPlanes, gl_MaxTextureUnits built-in constants and state
// pending: E0300 gl_NormalScale, gl_ClipPlane[n] and gl_TextureEnvColor[n] state and the gl_MaxClipPlanes/gl_MaxTextureUnits constants are not lowered: Unknown variable: gl_NormalScale
#version 110

void main()
{
    vec3 n = gl_NormalScale * (gl_NormalMatrix * gl_Normal);
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    float planeDist = dot(eye, gl_ClipPlane[0]);
    float k = float(gl_MaxClipPlanes + gl_MaxTextureUnits) / 16.0;
    gl_FrontColor = vec4(n * 0.5 + 0.5, 1.0) * (0.5 + 0.5 * gl_TextureEnvColor[0]) + vec4(0.1 * planeDist * k);
    gl_Position = ftransform();
}
