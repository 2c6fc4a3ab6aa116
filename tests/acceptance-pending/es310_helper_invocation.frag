#version 310 es
// exercises: ESSL 3.10 gl_HelperInvocation read in a fragment shader (false for every visible pixel), combined with texture sampling and derivatives in uniform control flow
// pending: E0300 GLSL error: Unknown variable: gl_HelperInvocation
precision mediump float;

uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

void main() {
    vec4 c = texture(u_tex, v_uv);
    float helper = gl_HelperInvocation ? 1.0 : 0.0;
    vec2 d = fwidth(v_uv) * 32.0;
    o_color = vec4(mix(c.rgb, vec3(1.0, 0.0, 1.0), helper) * (0.8 + 0.2 * clamp(d.x + d.y, 0.0, 1.0)), 1.0);
}
