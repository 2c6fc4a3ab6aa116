// exercises: GLSL 4.50 gl_HelperInvocation (false for every fragment that writes the frame), read in uniform control flow next to a derivative, gl_FrontFacing alongside
// pending: E0300 GLSL error: Unknown variable: gl_HelperInvocation
#version 450 core

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 fragColor;

void main()
{
    float d = fwidth(uv.x) * 20.0;
    vec3 col = vec3(uv, 0.3) * 0.8 + vec3(d);
    if (gl_HelperInvocation)
        col = vec3(1.0, 0.0, 1.0);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
