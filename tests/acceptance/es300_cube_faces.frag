#version 300 es
// exercises: ESSL 3.00 cube-map face orientation: the plane split into 3x2 regions, each sampling one face (+X, -X, +Y, -Y, +Z, -Z) with in-face s/t offsets, textureLod at level 0 so every face shows its labelled orientation
precision highp float;

uniform samplerCube u_cube;

in vec2 v_uv;
out vec4 o_color;

void main() {
    vec2 cell = floor(v_uv * vec2(3.0, 2.0));
    vec2 f = fract(v_uv * vec2(3.0, 2.0)) * 1.6 - 0.8;     // -0.8..0.8 inside the face
    int face = int(cell.x) + 3 * int(cell.y);
    vec3 dir;
    if (face == 0) dir = vec3(1.0, f.y, f.x);
    else if (face == 1) dir = vec3(-1.0, f.y, f.x);
    else if (face == 2) dir = vec3(f.x, 1.0, f.y);
    else if (face == 3) dir = vec3(f.x, -1.0, f.y);
    else if (face == 4) dir = vec3(f.x, f.y, 1.0);
    else dir = vec3(f.x, f.y, -1.0);
    o_color = vec4(textureLod(u_cube, dir, 0.0).rgb, 1.0);
}
