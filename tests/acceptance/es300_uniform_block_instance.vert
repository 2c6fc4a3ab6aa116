#version 300 es
// exercises: ESSL 3.00 std140 uniform blocks with instance names (u_camera.viewProjection, u_object.model), a struct inside a block, layout(location) inputs, mat3 normal matrix from mat4
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;

struct Transform {
    mat4 model;
    vec4 tint;
};

layout(std140) uniform Camera {
    mat4 viewProjection;
    vec3 position;
    float time;
} u_camera;

layout(std140) uniform Object {
    Transform xf;
    float wobble;
} u_object;

out vec3 v_normal;
out vec3 v_toCamera;
out vec2 v_uv;
out vec4 v_tint;

void main() {
    vec3 p = a_position;
    p.y += sin(p.x * 4.0 + u_camera.time) * u_object.wobble;
    vec4 world = u_object.xf.model * vec4(p, 1.0);
    v_normal = mat3(u_object.xf.model) * a_normal;
    v_toCamera = u_camera.position - world.xyz;
    v_uv = a_uv;
    v_tint = u_object.xf.tint;
    gl_Position = u_camera.viewProjection * world;
}
