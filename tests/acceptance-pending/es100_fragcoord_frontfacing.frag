// exercises: ES 1.00 fragment built-ins: gl_FragCoord (xy in pixels and z depth), gl_FrontFacing for two-sided colouring, gl_FragData[0] as the single colour output, built-in constants gl_MaxTextureImageUnits, gl_MaxDrawBuffers and gl_MaxVaryingVectors in expressions
// pending: E0300 GLSL error: Unknown variable: gl_MaxTextureImageUnits (built-in constants gl_MaxDrawBuffers, gl_MaxVaryingVectors too)
#version 100
precision highp float;

uniform sampler2D u_tex;
uniform vec2 u_resolution;

varying vec2 v_uv;

void main()
{
    vec2 screen = gl_FragCoord.xy / max(u_resolution, vec2(1.0));
    float depth = clamp(gl_FragCoord.z, 0.0, 1.0);
    vec3 c = texture2D(u_tex, v_uv).rgb;
    c = gl_FrontFacing ? c : c.bgr * 0.5;
    float caps = float(gl_MaxTextureImageUnits >= 8) * float(gl_MaxDrawBuffers >= 1) * float(gl_MaxVaryingVectors >= 8);
    c *= 0.7 + 0.3 * vec3(screen, depth);
    gl_FragData[0] = vec4(c * caps, 1.0);
}
