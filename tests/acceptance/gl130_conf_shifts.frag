// exercises: GLSL 1.30 << and >> on int, uint, ivec and uvec, vector shifted by a scalar and by a vector of counts, >> of a negative int extends the sign, <<= and >>= compound forms, shift counts kept below 32
#version 130

uniform int amount;
in vec2 uv;
out vec4 fragColor;

void main()
{
    int x = int(uv.x * 255.0);
    int y = int(uv.y * 255.0);
    int s = amount;                           // 1..3
    int l = x << s;
    int r = y >> s;
    int neg = (-y) >> 2;                      // arithmetic: stays negative
    uint u = uint(x) << 24;
    uint ur = u >> 28;                        // top nibble of x
    ivec2 iv = ivec2(x, y) >> 4;              // by a scalar
    uvec3 uv3 = uvec3(uint(x)) >> uvec3(1u, 3u, 5u);
    ivec3 sh = ivec3(1) << ivec3(2, 4, 6);
    int acc = y;
    acc <<= 2;
    acc >>= 3;

    vec3 col;
    col.r = float(l) / float(255 << s) * 0.5 + float(ur) / 15.0 * 0.5;
    col.g = float(r) / float(255 >> s) * 0.4 + float(-neg) / 64.0 * 0.3 + float(iv.x + iv.y) / 30.0 * 0.3;
    col.b = float(uv3.x + uv3.y + uv3.z) / 170.0 * 0.5 + float(sh.x + sh.y + sh.z) / 84.0 * 0.2 + float(acc) / 128.0 * 0.3;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
