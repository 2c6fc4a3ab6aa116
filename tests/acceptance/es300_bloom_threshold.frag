#version 300 es
// exercises: ESSL 3.00 bloom bright-pass and 9-tap Gaussian on a full-screen quad: const float weights[5] array, textureOffset with constant ivec2 offsets in an unrolled form, soft knee threshold with smoothstep, max3 luminance, additive composite
precision mediump float;

uniform sampler2D u_scene;
uniform float u_threshold;
uniform float u_intensity;

in vec2 v_uv;
out vec4 o_color;

const float weights[5] = float[5](0.227027, 0.1945946, 0.1216216, 0.054054, 0.016216);

vec3 bright(vec3 c) {
    float m = max(c.r, max(c.g, c.b));
    float knee = smoothstep(u_threshold - 0.2, u_threshold + 0.2, m);
    return c * knee;
}

void main() {
    vec3 base = texture(u_scene, v_uv).rgb;
    vec3 sum = bright(base) * weights[0];
    sum += bright(textureOffset(u_scene, v_uv, ivec2(1, 0)).rgb) * weights[1];
    sum += bright(textureOffset(u_scene, v_uv, ivec2(-1, 0)).rgb) * weights[1];
    sum += bright(textureOffset(u_scene, v_uv, ivec2(2, 0)).rgb) * weights[2];
    sum += bright(textureOffset(u_scene, v_uv, ivec2(-2, 0)).rgb) * weights[2];
    sum += bright(textureOffset(u_scene, v_uv, ivec2(0, 3)).rgb) * weights[3];
    sum += bright(textureOffset(u_scene, v_uv, ivec2(0, -3)).rgb) * weights[3];
    sum += bright(textureOffset(u_scene, v_uv, ivec2(4, 4)).rgb) * weights[4];
    sum += bright(textureOffset(u_scene, v_uv, ivec2(-4, -4)).rgb) * weights[4];
    o_color = vec4(clamp(base + sum * u_intensity, 0.0, 1.0), 1.0);
}
