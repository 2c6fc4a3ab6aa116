// exercises: ES 1.00 vertex side of a sphere-map (matcap) pair computed per vertex as GL_SPHERE_MAP texgen does: view-space normal through a uniform mat3 normal matrix, reflect of the eye vector, m = 2*sqrt(rx^2 + ry^2 + (rz+1)^2), varying vec2 texture coordinate r.xy/m + 0.5
#version 100

uniform mat4 u_modelView;
uniform mat4 u_projection;
uniform mat3 u_normalMatrix;

attribute vec3 a_position;
attribute vec3 a_normal;

varying vec2 v_sphereUv;
varying vec3 v_viewNormal;
varying vec3 v_viewPos;

void main() {
    vec4 vp = u_modelView * vec4(a_position, 1.0);
    vec3 n = normalize(u_normalMatrix * a_normal);
    vec3 e = normalize(vp.xyz);
    vec3 r = reflect(e, n);
    float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0)) + 1e-3;
    v_sphereUv = r.xy / m + 0.5;
    v_viewNormal = n;
    v_viewPos = vp.xyz;
    gl_Position = u_projection * vp;
}
