// exercises: GLSL 1.30 compound assignment with matrices: v *= m (the row vector v * m, not m * v), m *= n (m * n), a swizzled v.yx *= mat2, scalar *= on a matrix, the results compared through a non-symmetric rotation-shear matrix
#version 130

uniform float angle;

in vec2 uv;
out vec4 fragColor;

void main()
{
    float c = cos(angle + 0.4), s = sin(angle + 0.4);
    mat2 rot = mat2(c, s, -s, c);
    mat2 shear = mat2(1.0, 0.0, 0.6, 1.0);
    vec2 p = uv - 0.5;
    vec2 rowForm = p;
    rowForm *= rot;                             // p * rot: rotates the other way
    vec2 colForm = rot * p;
    mat2 m = rot;
    m *= shear;                                 // rot * shear
    vec2 sheared = m * p;
    vec3 q = vec3(p, 0.5);
    q.yx *= shear;                              // (q.y, q.x) * shear, written back swizzled
    mat3 k = mat3(1.0);
    k *= 0.8;
    vec2 g1 = sin(rowForm * 14.0), g2 = sin(colForm * 14.0), g3 = sin(sheared * 14.0);
    vec3 col = vec3(smoothstep(-0.3, 0.3, g1.x * g1.y),
                    smoothstep(-0.3, 0.3, g2.x * g2.y),
                    smoothstep(-0.3, 0.3, g3.x * g3.y)) * 0.7;
    col += (k * q) * 0.3;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
