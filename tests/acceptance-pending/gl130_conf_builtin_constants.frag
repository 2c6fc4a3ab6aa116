// exercises: GLSL 1.30 built-in constants gl_MaxTextureUnits, gl_MaxTextureCoords, gl_MaxVertexAttribs, gl_MaxDrawBuffers, gl_MaxTextureImageUnits, gl_MaxCombinedTextureImageUnits, gl_MaxVertexTextureImageUnits, gl_MaxFragmentUniformComponents, gl_MaxVaryingFloats, gl_MaxClipDistances, gl_MaxLights, gl_MaxClipPlanes; each compared only against its guaranteed minimum, since the exact value is the implementation's
// pending: E0300 GLSL error: Unknown variable: gl_MaxTextureUnits (only gl_MaxTextureCoords and gl_MaxLights are known; gl_MaxDrawBuffers, gl_MaxTextureImageUnits, gl_MaxVertexAttribs, gl_MaxVaryingFloats, gl_MaxClipDistances, ... are not)
#version 130

uniform sampler2D tex;
in vec2 uv;
out vec4 fragColor;

void main()
{
    int ok = 0;
    ok += gl_MaxTextureUnits >= 2 ? 1 : 0;
    ok += gl_MaxTextureCoords >= 8 ? 1 : 0;
    ok += gl_MaxVertexAttribs >= 16 ? 1 : 0;
    ok += gl_MaxDrawBuffers >= 1 ? 1 : 0;
    ok += gl_MaxTextureImageUnits >= 16 ? 1 : 0;
    ok += gl_MaxCombinedTextureImageUnits >= 16 ? 1 : 0;
    ok += gl_MaxVertexTextureImageUnits >= 0 ? 1 : 0;
    ok += gl_MaxFragmentUniformComponents >= 1024 ? 1 : 0;
    ok += gl_MaxVaryingFloats >= 32 ? 1 : 0;
    ok += gl_MaxClipDistances >= 8 ? 1 : 0;
    ok += gl_MaxLights >= 8 ? 1 : 0;
    ok += gl_MaxClipPlanes >= 6 ? 1 : 0;
    int taps = min(gl_MaxDrawBuffers, 1) + min(gl_MaxTextureUnits, 2);   // 3 on every implementation
    vec3 acc = vec3(0.0);
    for (int i = 0; i < taps; i++)
        acc += texture(tex, uv + vec2(float(i) * 0.02, 0.0)).rgb;
    vec3 col = acc / float(taps);
    if (ok != 12)
        col = vec3(1.0, 0.0, 1.0);
    fragColor = vec4(col, 1.0);
}
