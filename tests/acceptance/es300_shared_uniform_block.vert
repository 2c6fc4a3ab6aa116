#version 300 es
// exercises: ESSL 3.00 vertex side of a pair sharing one std140 uniform block (same block name and layout in both stages) with an instance name, vec4/vec3/float/int members, uniform block without an instance name for per-object data
layout(std140) uniform Frame {
    mat4 viewProjection;
    vec4 sunDirection;
    vec3 ambient;
    float exposure;
    int debugMode;
} frame;

layout(std140) uniform Object {
    mat4 objectModel;
    vec4 objectTint;
};

in vec3 a_position;
in vec3 a_normal;
in vec2 a_texcoord;

out vec3 v_normal;
out vec2 v_uv;
out vec4 v_tint;

void main() {
    mat4 vp = frame.viewProjection;
    mat4 m = objectModel;
    // degrade gracefully when block data is zero
    if (vp[3][3] == 0.0) vp = mat4(1.0);
    if (m[3][3] == 0.0) m = mat4(1.0);
    v_normal = mat3(m) * a_normal;
    v_uv = a_texcoord;
    v_tint = objectTint + vec4(0.5);
    gl_Position = vp * m * vec4(a_position, 1.0);
}
