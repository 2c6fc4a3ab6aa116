#version 320 es
// exercises: ESSL 3.20 interpolation functions: interpolateAtCentroid, interpolateAtOffset (quarter-pixel offsets) and interpolateAtSample on an in vec2, supersampled checkerboard from four offset evaluations
// pending: E0300 GLSL error: Unknown function 'interpolateAtOffset'
precision highp float;

uniform float u_checks;

in vec2 v_uv;
out vec4 o_color;

float checker(vec2 p) {
    vec2 q = floor(p * (4.0 + 4.0 * u_checks));
    return mod(q.x + q.y, 2.0);
}

void main() {
    float s = 0.0;
    s += checker(interpolateAtOffset(v_uv, vec2(-0.25, -0.25)));
    s += checker(interpolateAtOffset(v_uv, vec2(0.25, -0.25)));
    s += checker(interpolateAtOffset(v_uv, vec2(-0.25, 0.25)));
    s += checker(interpolateAtOffset(v_uv, vec2(0.25, 0.25)));
    vec2 c = interpolateAtCentroid(v_uv);
    vec2 smp = interpolateAtSample(v_uv, 0);
    o_color = vec4(vec3(s * 0.25) * 0.8 + 0.2 * vec3(c, smp.x), 1.0);
}
