// exercises: GLSL 4.00 bit-field built-ins on int, uint and vector overloads: bitfieldExtract (int sign-extends, uint does not), bitfieldInsert, bitfieldReverse, bitCount of an int, findLSB and findMSB (of uint, int, of zero and of -1, which give -1), each folded into a colour channel
#version 400 core

in vec2 uv;
out vec4 fragColor;

void main()
{
    uint x = uint(uv.x * 255.0);
    uint y = uint(uv.y * 255.0);
    int sx = bitfieldExtract(int(x), 4, 4);                // sign-extended 4-bit field: -8..7
    uint ux = bitfieldExtract(x, 4, 4);                    // 0..15
    ivec2 fx = bitfieldExtract(ivec2(x, y), 0, 3);
    uint ins = bitfieldInsert(y, x, 4, 4);
    uvec2 ins2 = bitfieldInsert(uvec2(0u), uvec2(x, y), 1, 3);
    uint rev = bitfieldReverse(x) >> 24;                   // x's low byte reversed
    ivec2 revi = bitfieldReverse(ivec2(1, 2));             // 1 -> sign bit set, 2 -> positive
    int bc = bitCount(int(x));
    ivec3 bc3 = bitCount(ivec3(int(x), int(y), int(x ^ y)));
    int lsb = findLSB(x);
    int lsbZero = findLSB(0u);                             // -1
    ivec2 lsb2 = findLSB(uvec2(x | 256u, 12u));
    int msb = findMSB(y);
    ivec2 msbi = findMSB(ivec2(int(x), -1));               // -1 for -1

    vec3 col = vec3(0.0);
    col.r = float(ux) / 15.0 * 0.3 + float(sx + 8) / 15.0 * 0.3 + float(rev) / 255.0 * 0.3;
    col.g = float(fx.x + fx.y) / 14.0 * 0.3 + float(ins & 255u) / 255.0 * 0.4 + float(ins2.x + ins2.y) / 28.0 * 0.2;
    col.b = float(bc) / 8.0 * 0.2 + float(bc3.z) / 8.0 * 0.2 + float(lsb + 1) / 9.0 * 0.15 + float(msb + 1) / 9.0 * 0.15
          + float(lsbZero + msbi.y + 2) * 0.5 + float(lsb2.y) * 0.02 + (revi.x < 0 && revi.y > 0 ? 0.1 : 0.0) + float(msbi.x >= 0 ? 1 : 0) * 0.05;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
