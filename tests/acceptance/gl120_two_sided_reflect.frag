// exercises: GLSL 1.20 two-sided reflection: a normal flipped on gl_FrontFacing (n = -n, a ternary), a helper returning normalize(), textureCube with reflect (no W0022)
#version 120
uniform samplerCube env;
varying vec3 normal;
varying vec3 view;
vec3 unitNormal() { return normalize(normal); }
void main() {
    vec3 n = normalize(normal);
    if (!gl_FrontFacing) n = -n;
    vec3 m = gl_FrontFacing ? n : -n;
    vec3 i = normalize(view);
    gl_FragColor = textureCube(env, reflect(i, n) + reflect(i, m) + reflect(i, unitNormal()));
}
