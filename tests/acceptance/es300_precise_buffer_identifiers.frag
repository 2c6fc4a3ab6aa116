#version 300 es
// exercises: ESSL 3.00 `precise` and `buffer` as identifiers (keywords only from ESSL 3.10), a float named precise used as a blend weight, texture() on a sampler named buffer
precision mediump float;

uniform sampler2D buffer;
uniform sampler2D u_history;
uniform float precise;

in vec2 v_uv;
out vec4 o_color;

void main() {
    vec4 current = texture(buffer, v_uv);
    vec4 history = texture(u_history, v_uv);
    vec4 lo = min(current, history);
    vec4 hi = max(current, history);
    o_color = clamp(mix(current, history, precise), lo, hi);
}
