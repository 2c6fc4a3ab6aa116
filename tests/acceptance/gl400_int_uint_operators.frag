// exercises: #version 400 core integer and unsigned operators: + - * / % on int and uint (positive operands), << >> & | ^ ~ on ivec2/uvec2, compound <<= >>= &= |= ^= %= /=, int/uint/float conversions, bitwise dither from gl_FragCoord
#version 400 core
uniform sampler2D baseMap;
uniform int levels;

in vec2 vUv;
out vec4 FragColor;

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    uvec2 u = uvec2(p);
    int bayer = ((p.x & 1) << 1 | (p.y & 1)) ^ ((p.x >> 1) & 1);
    uint mask = (u.x ^ u.y) & 7u;
    mask |= (u.x & 1u) << 3;
    mask <<= 1;
    mask >>= 1;
    mask &= 15u;
    mask ^= 2u;
    int q = p.x * 3 + p.y / 5 - p.x % 7;
    q %= 11;
    q /= 2;
    uint inv = ~u.x & 31u;
    uint r = (u.y * 7u + 3u) / 5u % 13u;

    vec3 base = texture(baseMap, vUv).rgb;
    float n = float(levels + 3);
    vec3 posterised = floor(base * n + float(bayer) / 4.0) / n;
    vec3 noise = vec3(float(mask) / 15.0, float(q) / 8.0, float(inv + r) / 44.0);
    FragColor = vec4(mix(posterised, noise, 0.25), 1.0);
}
