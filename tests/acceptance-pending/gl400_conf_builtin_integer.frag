// exercises: GLSL 4.00 integer built-ins on scalar and vector overloads: uaddCarry and usubBorrow (with carry/borrow out), umulExtended and imulExtended (high and low words), bitfieldExtract (int sign-extends, uint does not), bitfieldInsert, bitfieldReverse, bitCount, findLSB and findMSB (of int, uint and of zero, which gives -1)
// pending: E0300 GLSL error: Unknown function 'uaddCarry' (usubBorrow, umulExtended, imulExtended likewise; bitCount of a uint fails validation)
#version 400 core

in vec2 uv;
out vec4 fragColor;

void main()
{
    uint x = uint(uv.x * 255.0);
    uint y = uint(uv.y * 255.0);
    uint carry;
    uint sum = uaddCarry(4294967295u, x, carry);          // wraps to x - 1 where x > 0, carry 1
    uvec2 borrow2;
    uvec2 diff = usubBorrow(uvec2(x, y), uvec2(128u), borrow2);
    uint hi, lo;
    umulExtended(x * 16777216u, 256u, hi, lo);            // hi is x, lo is 0
    int ihi, ilo;
    imulExtended(-int(y), 65536 * 256, ihi, ilo);          // negative product: hi is -1 or below
    int sx = bitfieldExtract(int(x), 4, 4);                // sign-extended 4-bit field
    uint ux = bitfieldExtract(x, 4, 4);                    // plain
    ivec2 fx = bitfieldExtract(ivec2(x, y), 0, 3);
    uint ins = bitfieldInsert(y, x, 4, 4);
    uvec2 ins2 = bitfieldInsert(uvec2(0u), uvec2(x, y), 1, 3);
    uint rev = bitfieldReverse(x) >> 24;                   // x's low byte reversed
    ivec2 revi = bitfieldReverse(ivec2(1, 2));             // top bits set
    int bc = bitCount(x);
    ivec3 bc3 = bitCount(uvec3(x, y, x ^ y));
    int lsb = findLSB(x);
    int lsbZero = findLSB(0u);                             // -1
    int msb = findMSB(y);
    ivec2 msbi = findMSB(ivec2(int(x), -1));               // -1 for -1 too

    vec3 col = vec3(0.0);
    col.r = float(sum + carry) / 255.0 * 0.3 + float(hi) / 255.0 * 0.2 + float(lo) + float(ux) / 15.0 * 0.2 + float(sx + 8) / 15.0 * 0.1 + float(rev) / 255.0 * 0.2;
    col.g = float(diff.x >> 24) / 255.0 * 0.1 + float(borrow2.x + borrow2.y) * 0.15 + float(fx.x + fx.y) / 14.0 * 0.2 + float(ins & 255u) / 255.0 * 0.3 + float(ins2.x + ins2.y) / 28.0 * 0.1;
    col.b = float(bc) / 8.0 * 0.2 + float(bc3.z) / 8.0 * 0.2 + float(lsb + 1) / 9.0 * 0.15 + float(msb + 1) / 9.0 * 0.15 + float(lsbZero + msbi.y + 2) * 0.1
          + (ihi < 0 ? 0.1 : 0.0) + float(revi.x < 0 && revi.y > 0 ? 1 : 0) * 0.05 + float(msbi.x >= 0 ? 1 : 0) * 0.0 + float(ilo == 0 ? 0 : 1) * 0.0;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
