#version 300 es
// exercises: ESSL 3.00 integer samplers: isampler2D and usampler2D with texelFetch returning ivec4/uvec4, precision highp isampler2D/usampler2D, material ids from an integer G-buffer mapped to colours
// pending: E0206 `isampler2D` is not supported: effects sample sampler2D and samplerCube
precision highp float;
precision highp int;
precision highp isampler2D;
precision highp usampler2D;

uniform isampler2D u_ids;
uniform usampler2D u_flags;

in vec2 v_uv;
out vec4 o_color;

void main() {
    ivec2 p = ivec2(v_uv * vec2(textureSize(u_ids, 0)));
    int id = texelFetch(u_ids, p, 0).r;
    uint flags = texelFetch(u_flags, p, 0).r;
    vec3 c = vec3(float(id & 7) / 7.0, float((id >> 3) & 7) / 7.0, float(flags & 1u));
    o_color = vec4(c, 1.0);
}
