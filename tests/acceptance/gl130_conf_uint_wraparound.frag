// exercises: GLSL 1.30 unsigned wrap-around (well defined modulo 2^32): 0u - 1u is 4294967295u, addition and multiplication past 2^32, uvec2 arithmetic wrapping component-wise, a multiplicative integer hash on uint (well defined, unlike the float sin hash), shifts to pull bits back down into a float colour
#version 130

uniform uint seed;
in vec2 uv;
out vec4 fragColor;

uint hash(uint x)
{
    x ^= x >> 16;
    x *= 2146121005u;        // wraps
    x ^= x >> 15;
    x *= 2221713035u;
    x ^= x >> 16;
    return x;
}

void main()
{
    uint cx = uint(uv.x * 8.0);
    uint cy = uint(uv.y * 8.0);
    uint m = 0u - 1u;                         // all ones
    uint wrapAdd = m + cx + 1u;               // == cx
    uint big = 3000000000u;
    uint wrapMul = big * 2u;                  // 6e9 - 2^32 = 1705032704
    uvec2 v = uvec2(cx, cy) - uvec2(1u);      // 0 - 1 wraps where the cell is 0
    uint h = hash(cx + cy * 8u + seed);

    vec3 col;
    col.r = float(h & 255u) / 255.0 * 0.6 + float(wrapAdd) / 8.0 * 0.4;
    col.g = float((h >> 8) & 255u) / 255.0 * 0.6 + ((wrapMul == 1705032704u) ? 0.3 : 0.0);
    col.b = float(v.x >> 29) / 7.0 * 0.5 + float(v.y >> 28) / 15.0 * 0.5;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
