#version 300 es
// exercises: ESSL 3.00 gl_InstanceID-driven instancing (a 1-instance draw still exercises it): instance offset from int division and %, colour per instance, layout(location) inputs, out vec3/vec2
layout(location = 0) in vec3 a_position;
layout(location = 2) in vec2 a_texcoord;

uniform mat4 u_viewProjection;
uniform float u_spacing;

out vec3 v_color;
out vec2 v_uv;

void main() {
    int id = gl_InstanceID;
    int col = id % 4;
    int row = id / 4;
    vec2 offset = vec2(float(col), float(row)) * u_spacing * 0.1;
    float scale = 1.0 - 0.1 * float(col + row);
    v_color = vec3(0.5 + 0.5 * a_texcoord, float(id + 1) / 4.0);
    v_uv = a_texcoord;
    gl_Position = u_viewProjection * vec4(a_position * scale + vec3(offset, 0.0), 1.0);
}
