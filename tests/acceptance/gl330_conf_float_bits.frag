// exercises: GLSL 3.30 floatBitsToInt, floatBitsToUint, intBitsToFloat, uintBitsToFloat on float and vector overloads: IEEE-754 bit patterns of known values (1.0 is 0x3F800000), sign-bit flip through uint xor, exponent field extraction, a round trip bits -> float -> bits
#version 330 core

in vec2 uv;
out vec4 fragColor;

void main()
{
    uint one = floatBitsToUint(1.0);                    // 1065353216u
    int two = floatBitsToInt(2.0);                      // 1073741824
    uvec2 bits = floatBitsToUint(uv);
    ivec3 ib = floatBitsToInt(vec3(uv, 0.5));
    uint expo = (bits.x >> 23) & 255u;                  // 122..126 for uv in (0.05, 0.95)
    float negX = uintBitsToFloat(bits.x ^ 2147483648u); // -uv.x
    vec2 back = uintBitsToFloat(bits);                  // uv exactly
    vec4 fromI = intBitsToFloat(ivec4(ib, two));        // (uv, 0.5, 2.0)
    // drop the low 16 mantissa bits: a visible quantisation of uv.y
    float coarse = uintBitsToFloat(bits.y & 4294901760u);
    vec3 col;
    col.r = float(expo - 120u) / 8.0 + (back.x - uv.x) * 1000.0;
    col.g = coarse * 0.7 + (one == 1065353216u ? 0.2 : 0.0) + (fromI.w == 2.0 ? 0.1 : 0.0);
    col.b = -negX * 0.5 + fromI.z * 0.5 * fromI.y;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
