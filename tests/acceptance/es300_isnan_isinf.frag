#version 300 es
// exercises: ESSL 3.00 isnan/isinf on a reconstructed view-space normal (octahedral decoding divides by a texture value), bvec with any(), highp float, texture()
precision highp float;

uniform sampler2D u_normalBuffer;
uniform sampler2D u_colorBuffer;

in vec2 v_uv;
out vec4 o_color;

vec3 decodeOct(vec2 e) {
    vec3 v = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    if (v.z < 0.0)
        v.xy = (1.0 - abs(v.yx)) * sign(v.xy);
    return v / length(v);
}

void main() {
    vec4 enc = texture(u_normalBuffer, v_uv);
    vec3 n = decodeOct(enc.xy * 2.0 - 1.0);
    if (any(isnan(n)) || any(isinf(n)))
        n = vec3(0.0, 0.0, 1.0);
    float depthRatio = enc.z / enc.w;
    if (isnan(depthRatio) || isinf(depthRatio))
        depthRatio = 1.0;
    vec3 c = texture(u_colorBuffer, v_uv).rgb;
    o_color = vec4(c * (0.5 + 0.5 * n.z) * clamp(depthRatio, 0.0, 1.0), 1.0);
}
