// exercises: GLSL 1.30 integer literal forms: decimal, octal (017 == 15, 0 alone), hexadecimal with either case of digits and prefix (0x1F, 0XaB), the u/U suffix on decimal, octal and hex (10u, 017u, 0xFFu, 0X10U), literals in ivec/uvec constructors and as shift counts
#version 130

in vec2 uv;
out vec4 fragColor;

void main()
{
    int dec = 15;
    int oct = 017;
    int hexa = 0x0f;
    int hexb = 0XaB;            // 171
    int zero = 0;
    uint ud = 10u;
    uint uo = 017u;             // 15
    uint uh = 0xFFu;
    uint uH = 0X10U;            // 16
    ivec3 iv = ivec3(010, 0x8, 8);
    bool same = dec == oct && oct == hexa && uint(oct) == uo && iv.x == iv.y && iv.y == iv.z;

    int cx = int(uv.x * 16.0);
    int cy = int(uv.y * 16.0);
    vec3 col;
    col.r = float(cx & hexa) / float(dec) * 0.7 + float(zero) + float(hexb - 170) * 0.1;
    col.g = float((uint(cy) * uH) & uh) / 255.0 * 0.7 + float(ud) * 0.02;
    col.b = same ? 0.2 + 0.6 * uv.x * uv.y : 1.0;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
