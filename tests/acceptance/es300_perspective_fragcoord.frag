#version 300 es
// exercises: ESSL 3.00 fragment side of a pair: gl_FragCoord.w (1 / clip w) against the interpolated eye depth, gl_FragCoord.z depth remapped to a visible range, perspective-correct uv checker with smoothstep edges
precision highp float;

uniform sampler2D u_tex;

in float v_eyeDepth;
in vec2 v_uv;
out vec4 o_color;

void main() {
    float invW = gl_FragCoord.w;                      // 1 / w_clip = 1 / eye depth for a standard projection
    float ratio = clamp(invW * v_eyeDepth, 0.0, 2.0) * 0.5;
    float z = clamp((gl_FragCoord.z - 0.9) * 8.0, 0.0, 1.0);
    vec3 tex = texture(u_tex, v_uv).rgb;
    o_color = vec4(tex * 0.6 + vec3(ratio, z, invW) * 0.3, 1.0);
}
