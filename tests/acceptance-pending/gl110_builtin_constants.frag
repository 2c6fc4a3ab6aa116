// exercises: GLSL 1.10 implementation-limit built-in constants: gl_MaxLights, gl_MaxClipPlanes, gl_MaxTextureUnits, gl_MaxTextureCoords, gl_MaxVertexAttribs, gl_MaxVertexUniformComponents, gl_MaxVaryingFloats, gl_MaxVertexTextureImageUnits, gl_MaxCombinedTextureImageUnits, gl_MaxTextureImageUnits, gl_MaxFragmentUniformComponents, gl_MaxDrawBuffers, clamped so any conforming value gives the same picture
// pending: E0300 only gl_MaxLights and gl_MaxTextureCoords of the implementation-limit constants are known: Unknown variable: gl_MaxClipPlanes
#version 110

varying vec3 color;

void main()
{
    // every limit is at least its minimum, so each min() picks the minimum
    float a = (min(float(gl_MaxLights), 8.0) + min(float(gl_MaxClipPlanes), 6.0) + min(float(gl_MaxTextureUnits), 2.0) + min(float(gl_MaxTextureCoords), 2.0));
    float b = (min(float(gl_MaxVertexAttribs), 16.0) + min(float(gl_MaxVertexUniformComponents), 512.0) + min(float(gl_MaxVaryingFloats), 32.0));
    float c = (min(float(gl_MaxVertexTextureImageUnits), 0.0) + min(float(gl_MaxCombinedTextureImageUnits), 2.0) + min(float(gl_MaxTextureImageUnits), 2.0));
    float d = (min(float(gl_MaxFragmentUniformComponents), 64.0) + min(float(gl_MaxDrawBuffers), 1.0));
    gl_FragColor = vec4(color * (a / 18.0) * (b / 560.0) * (c / 4.0) * (d / 65.0), 1.0);
}
