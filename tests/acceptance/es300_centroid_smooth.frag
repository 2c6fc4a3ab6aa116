#version 300 es
// exercises: ESSL 3.00 fragment side of a pair: centroid in vec2 (atlas coordinates that must stay inside the primitive), smooth in vec3, plain in vec4 for the vertex stage's invariant output, half-texel inset of atlas coordinates with textureSize
precision mediump float;

uniform sampler2D u_atlas;

centroid in vec2 v_uv;
smooth in vec3 v_normal;
in vec4 v_color;

out vec4 o_color;

void main() {
    vec2 texel = 1.0 / vec2(textureSize(u_atlas, 0));
    vec2 uv = clamp(v_uv, texel * 0.5, 1.0 - texel * 0.5);
    vec3 n = normalize(v_normal + vec3(0.0, 0.0, 1e-3));
    float ndl = 0.4 + 0.6 * max(dot(n, normalize(vec3(0.3, 0.4, 1.0))), 0.0);
    o_color = vec4(texture(u_atlas, uv).rgb * mix(vec3(1.0), v_color.rgb, 0.3) * ndl, 1.0);
}
