// exercises: #version 400 core uaddCarry, usubBorrow, umulExtended, imulExtended (out parameters, uint and int), ~ on uint, uvec2(gl_FragCoord.xy), a 64-bit product's high word shown as a colour
// pending: E0300 GLSL error: Unknown function 'uaddCarry' (also usubBorrow, umulExtended, imulExtended)
#version 400 core
uniform sampler2D baseMap;

in vec2 vUv;
out vec4 fragColor;

void main()
{
    uvec2 p = uvec2(gl_FragCoord.xy);
    uint carry;
    uint sum = uaddCarry(~0u - 24u, p.x, carry);          // wraps (carry 1) when x > 24
    uint borrow;
    uint diff = usubBorrow(p.y, 20u, borrow);            // borrow 1 when y < 20
    uint hi, lo;
    umulExtended(p.x * 100000u + 7u, p.y * 100000u + 3u, hi, lo);
    int ihi, ilo;
    imulExtended(int(p.x) - 24, 300000000, ihi, ilo);     // negative products: ihi == -1

    vec3 base = texture(baseMap, vUv).rgb;
    vec3 bits = vec3(float(carry), float(borrow), float(ihi < 0));
    vec3 words = vec3(float(sum & 31u) / 31.0, float(diff & 15u) / 15.0, float(hi % 64u) / 63.0);
    float lowWord = float((lo >> 28) ^ uint(ilo & 7)) / 15.0;
    fragColor = vec4(base * 0.5 + bits * 0.2 + words * 0.2 + lowWord * 0.1, 1.0);
}
