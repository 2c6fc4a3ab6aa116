#version 300 es
// exercises: ESSL 3.00 vertex side of a pair drawn with the scene camera: model/view/projection semantics so clip w varies over the plane, eye-space depth out for comparison with gl_FragCoord.w in the fragment stage
uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;

in vec3 a_position;
in vec2 a_texcoord;

out float v_eyeDepth;
out vec2 v_uv;

void main() {
    vec4 eye = u_view * u_model * vec4(a_position, 1.0);
    v_eyeDepth = -eye.z;
    v_uv = a_texcoord;
    gl_Position = u_projection * eye;
}
