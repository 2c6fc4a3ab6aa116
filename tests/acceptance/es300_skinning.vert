#version 300 es
// exercises: ESSL 3.00 linear-blend skinning: uniform mat4 bone palette array indexed by constant ints, weights from a float vertex attribute, weighted sum of matrices, mat3 of the skin matrix for the normal, const int bone count
const int MAX_BONES = 4;

uniform mat4 u_bones[MAX_BONES];
uniform mat4 u_viewProjection;

in vec3 a_position;
in vec3 a_normal;
in vec2 a_texcoord;
in vec4 a_color;   // used as the four bone weights

out vec3 v_normal;
out vec2 v_uv;
out vec4 v_weights;

void main() {
    vec4 w = max(a_color, vec4(0.0)) + vec4(0.01);
    w /= dot(w, vec4(1.0));
    mat4 skin = u_bones[0] * w.x + u_bones[1] * w.y + u_bones[2] * w.z + u_bones[3] * w.w;
    vec4 pos = skin * vec4(a_position, 1.0);
    v_normal = mat3(skin) * a_normal;
    v_uv = a_texcoord;
    v_weights = w;
    gl_Position = u_viewProjection * pos;
}
