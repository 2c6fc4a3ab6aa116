// exercises: GLSL 1.50 every compound assignment operator: += -= *= /= on float, vec and with a scalar right-hand side, %= <<= >>= &= |= ^= on int, uint and ivec/uvec with scalar and vector right-hand sides, the value of a compound assignment used as an expression, chained a = b += c
// pending: E0301 validation failed: Operation Modulo can't work with ivec2 and int (i %= 17: vector % scalar is not splatted)
#version 150

uniform int bits;
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 v = vec3(uv, 0.5);
    v += 0.1;
    v -= vec3(0.05, 0.0, 0.1);
    v *= vec3(1.0, 0.9, 1.2);
    v /= 1.25;
    float f = 1.0;
    float g = (f *= 0.5) + 0.25;            // 0.75
    float h;
    h = f += 0.25;                          // both 0.75

    ivec2 i = ivec2(uv * 100.0);
    i %= 17;
    i <<= 1;
    i >>= ivec2(1, 2);
    i &= ivec2(15, 7);
    i |= 16;
    i ^= ivec2(bits);
    uvec3 u = uvec3(uint(bits), 5u, 9u);
    u %= uvec3(2u, 3u, 4u);
    u <<= 2u;
    u |= uvec3(1u);
    u ^= 2u;
    u &= uvec3(7u);

    vec3 col = v * 0.8;
    col.r += float(i.x) / 31.0 * 0.2;
    col.g += float(i.y) / 31.0 * 0.2 + (g - 0.75) + (h - 0.75);
    col.b += float(u.x + u.y + u.z) / 21.0 * 0.2;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
