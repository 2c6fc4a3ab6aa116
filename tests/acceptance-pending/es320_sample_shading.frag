#version 320 es
// exercises: ESSL 3.20 sample-shading built-ins: gl_SampleID, gl_SamplePosition, gl_NumSamples, gl_SampleMaskIn[0] and writing gl_SampleMask[0] (core in 3.20, no OES_sample_variables)
// pending: E0300 GLSL error: Unknown variable: gl_SamplePosition
precision mediump float;

uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

void main() {
    vec2 jitter = gl_SamplePosition - 0.5;
    float id = float(gl_SampleID) / float(max(gl_NumSamples, 1));
    vec3 c = textureLod(u_tex, v_uv + jitter * 0.01, 0.0).rgb;
    gl_SampleMask[0] = gl_SampleMaskIn[0];
    o_color = vec4(c * (0.9 + 0.1 * id), 1.0);
}
