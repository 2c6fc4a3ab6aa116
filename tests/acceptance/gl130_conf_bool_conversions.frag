// exercises: GLSL 1.30 bool(int), bool(float), bool(uint) (non-zero is true), float(bool)/int(bool) (true is 1), bvec2/bvec3/bvec4 from vectors and the reverse vec3(bvec3), ivec4(bvec4), logical operators on bools !, &&, ||, ^^, bool == bool
#version 130

uniform int mode;
in vec2 uv;
out vec4 fragColor;

void main()
{
    int k = int(uv.x * 4.0);                  // 0..3
    bool bk = bool(k);                        // false only in the first quarter
    bool bf = bool(uv.y - 0.05);              // true (varyings stay above 0.05)
    bool bu = bool(uint(mode));
    bvec3 bv = bvec3(vec3(float(k) - 1.0, uv.y * 2.0 - 1.0 > 0.0, 0.0));
    vec3 fv = vec3(bv);
    bvec4 b4 = bvec4(ivec4(k, k - 1, 0, 1));
    ivec4 i4 = ivec4(b4);
    bool x = bk ^^ bv.y;
    bool eq = bf == bu;

    vec3 col = vec3(0.2) + 0.2 * fv;
    col.r += 0.3 * float(bk) + 0.1 * float(i4.x + i4.y + i4.z + i4.w) / 3.0;
    col.g += 0.3 * float(x) * uv.y;
    col.b += 0.3 * float(eq && !bv.z) * uv.x + 0.1 * float(bf || bk);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
