#version 300 es
// exercises: ESSL 3.00 fragment side of a pair: flat in int, flat in uvec2, flat in vec3, centroid in vec2, smooth in vec3, invariant-qualified input matched by name, per-face colour lookup from a const vec3 array indexed by a flat int
precision mediump float;
precision highp int;

uniform sampler2D u_tex;

flat in int v_face;
flat in uvec2 v_cell;
flat in vec3 v_flatNormal;
centroid in vec2 v_uv;
smooth in vec3 v_smoothColor;
in vec4 v_position;

out vec4 o_color;

const vec3 kFaceColors[4] = vec3[4](vec3(0.9, 0.3, 0.3), vec3(0.3, 0.9, 0.3), vec3(0.3, 0.3, 0.9), vec3(0.9, 0.9, 0.3));

void main() {
    vec3 face = kFaceColors[clamp(v_face, 0, 3)];
    float cellShade = float((v_cell.x + v_cell.y) % 2u);
    vec3 tex = texture(u_tex, v_uv).rgb;
    vec3 c = mix(face, tex, 0.5) * (0.7 + 0.3 * cellShade);
    c = mix(c, v_smoothColor * v_flatNormal, 0.2);
    c *= 0.9 + 0.1 * clamp(v_position.w, 0.0, 1.0);
    o_color = vec4(c, 1.0);
}
