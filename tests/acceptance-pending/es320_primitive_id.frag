#version 320 es
// exercises: ESSL 3.20 gl_PrimitiveID as a fragment input without a geometry shader (triangle index), int ops on it for a per-triangle tint
// pending: E0301 validation failed: The type of [5] does not match the type stored in [6] (gl_PrimitiveID read into an int)
precision mediump float;
precision highp int;

uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

void main() {
    int id = gl_PrimitiveID;
    vec3 tint = vec3(float(id & 1), float((id >> 1) & 1), 0.5) * 0.3 + 0.7;
    o_color = vec4(texture(u_tex, v_uv).rgb * tint, 1.0);
}
