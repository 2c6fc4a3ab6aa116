#version 300 es
// exercises: ESSL 3.00 bit-casting built-ins: floatBitsToInt, floatBitsToUint (scalar and vector), intBitsToFloat, uintBitsToFloat; extracting the IEEE exponent and mantissa of a float, a fast inverse-square-root approximation, integer hashing of texel coordinates (no sine hash)
precision highp float;
precision highp int;

uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

uint hash(uint x) {
    x ^= x >> 16u;
    x *= 0x7feb352du;
    x ^= x >> 15u;
    x *= 0x846ca68bu;
    x ^= x >> 16u;
    return x;
}

void main() {
    float v = 0.25 + v_uv.x * 3.75;                 // 0.25..4
    uint bits = floatBitsToUint(v);
    int exponent = int((bits >> 23u) & 0xffu) - 127; // -2..2
    float mantissa = uintBitsToFloat((bits & 0x007fffffu) | 0x3f800000u); // 1..2
    int ibits = floatBitsToInt(v);
    float approx = intBitsToFloat(0x5f3759df - (ibits >> 1));
    approx *= 1.5 - 0.5 * v * approx * approx;       // one Newton step
    ivec2 vb = floatBitsToInt(vec2(1.0, -2.0));
    uvec3 ub = floatBitsToUint(vec3(0.5, 1.0, 2.0));
    vec2 back = intBitsToFloat(vb);
    vec3 backU = uintBitsToFloat(ub);
    uint h = hash(uint(v_uv.x * 16.0) + 16u * uint(v_uv.y * 16.0));
    float noise = float(h & 1023u) / 1023.0;
    vec3 c = texture(u_tex, v_uv).rgb * 0.5;
    c += 0.2 * vec3(float(exponent + 2) / 4.0, mantissa - 1.0, approx * 0.5);
    c += 0.1 * vec3(noise, back.x + back.y + 1.5, dot(backU, vec3(1.0)) / 3.5);
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
