#version 310 es
// exercises: ESSL 3.10 sampler2DMS: texelFetch(sampler2DMS, ivec2, sample) over 4 samples for a manual MSAA resolve, textureSize(sampler2DMS)
// pending: E0206 `sampler2DMS` is not supported: effects sample sampler2D and samplerCube
precision mediump float;
precision highp sampler2DMS;

uniform sampler2DMS u_msaa;

in vec2 v_uv;
out vec4 o_color;

void main() {
    ivec2 size = textureSize(u_msaa);
    ivec2 p = ivec2(v_uv * vec2(size));
    vec4 c = vec4(0.0);
    for (int s = 0; s < 4; s++) c += texelFetch(u_msaa, p, s);
    o_color = vec4(c.rgb * 0.25, 1.0);
}
