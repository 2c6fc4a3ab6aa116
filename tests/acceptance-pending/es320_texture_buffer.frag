#version 320 es
// exercises: ESSL 3.20 texture buffers: highp samplerBuffer with texelFetch(samplerBuffer, int) and textureSize, a palette lookup by index
// pending: E0206 `samplerBuffer` is not supported: effects sample sampler2D and samplerCube
precision mediump float;
precision highp samplerBuffer;

uniform samplerBuffer u_palette;

in vec2 v_uv;
out vec4 o_color;

void main() {
    int n = textureSize(u_palette);
    int idx = clamp(int(v_uv.x * float(n)), 0, n - 1);
    o_color = vec4(texelFetch(u_palette, idx).rgb, 1.0);
}
