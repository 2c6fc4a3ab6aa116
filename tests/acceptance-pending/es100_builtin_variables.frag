// exercises: ES 1.00 fragment built-in variables and constants: gl_FragCoord (xy and z), gl_FrontFacing, gl_DepthRange (near, far, diff), gl_FragData[0] as the output, gl_MaxDrawBuffers, gl_MaxTextureImageUnits, gl_MaxVaryingVectors
// pending: E0300 GLSL error: Unknown variable: gl_DepthRange
#version 100
precision mediump float;

uniform sampler2D u_tex;
uniform vec2 u_resolution;

varying vec2 v_uv;

void main()
{
    vec2 screen = gl_FragCoord.xy / max(u_resolution, vec2(1.0));
    float depthN = (gl_FragCoord.z - gl_DepthRange.near) / max(gl_DepthRange.diff, 1e-4);
    float farOk = gl_DepthRange.far > 0.5 ? 1.0 : 0.5;
    vec3 c = texture2D(u_tex, v_uv).rgb;
    c = gl_FrontFacing ? c : c.bgr * 0.5;
    float units = float(gl_MaxTextureImageUnits >= 8);
    float buffers = float(gl_MaxDrawBuffers >= 1);
    float vary = float(gl_MaxVaryingVectors >= 8);
    c *= 0.7 + 0.3 * vec3(fract(screen * 4.0), clamp(depthN, 0.0, 1.0));
    gl_FragData[0] = vec4(c * farOk * units * buffers * vary, 1.0);
}
