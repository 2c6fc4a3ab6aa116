// exercises: GLSL 1.30 constructors and conversions: vec4 from (vec2, float, float) and from a wider vector, scalar-fill vec3(x), mat3 from a scalar (diagonal), mat2 from two vec2 columns, mat3 from mat4 and mat4 from mat3, int(float) truncation, uint(int), float(uint), bool(float), bvec from vec, ivec from bvec, implicit int-to-float is absent (explicit float(i))
#version 130

uniform float k;

in vec3 color;
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec4 a = vec4(uv, 0.5, 1.0);
    vec3 b = vec3(a);                      // drops w
    vec2 c = vec2(color);                  // drops z
    vec3 fill = vec3(k);
    mat3 diag = mat3(0.5);                 // 0.5 on the diagonal
    mat2 m2 = mat2(vec2(0.8, 0.1), vec2(0.2, 0.9));
    mat4 m4 = mat4(diag);                  // 1 in the new corner
    mat3 back = mat3(m4);
    int i = int(uv.x * 7.9);               // truncates
    int neg = int(-uv.y * 3.5);            // truncates towards zero
    uint u = uint(i) + 1u;
    float f = float(u) / 9.0;
    bool on = bool(uv.y - 0.2 > 0.0 ? 1.0 : 0.0);
    bvec3 bv = bvec3(color - 0.5);         // nonzero -> true
    ivec3 iv = ivec3(bv);
    vec3 col = back * b + diag * fill * 0.3;
    col.xy += m2 * c * 0.2;
    col += vec3(iv) * 0.05 + f * 0.2 + 0.05 * float(-neg);
    col *= on ? 1.0 : 0.8;
    col *= m4[3][3];
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
