// exercises: GLSL 1.20 matrix-from-matrix constructors that grow or shrink: mat4(mat3) and mat3(mat2) (the rest from the identity), mat2(mat4) and mat3(mat4) (the upper-left part), mat2x3(mat3x2) and mat4x2(mat2x4) between non-square shapes, mat3x4(mat2), vector-from-matrix-column conversions
#version 120

varying vec3 color;
varying vec2 uv;

void main()
{
    mat2 r = mat2(0.8, 0.3, -0.2, 0.9);
    mat3 grown = mat3(r);                         // r in the corner, 1 at [2][2]
    mat4 grown4 = mat4(grown);                    // identity beyond
    mat3 big = mat3(0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9);
    mat2 corner = mat2(mat4(big));                // back to (0.1, 0.2, 0.4, 0.5)
    mat3 back = mat3(grown4);
    mat3x2 a = mat3x2(0.1, 0.2, 0.3, 0.4, 0.5, 0.6);
    mat2x3 b = mat2x3(a);                         // (0.1, 0.2, 0) (0.3, 0.4, 0)
    mat2x4 t = mat2x4(vec4(0.2, 0.4, 0.6, 0.8), vec4(0.1, 0.3, 0.5, 0.7));
    mat4x2 u = mat4x2(t);                         // (0.2, 0.4) (0.1, 0.3) (0, 0) (0, 0)
    mat3x4 w = mat3x4(r);                         // r, then 1 at [2][2]

    vec3 c1 = back * color;
    vec3 c2 = b * uv;
    vec2 c3 = u * vec4(color, 1.0);
    vec4 c4 = w * color;
    vec2 c5 = corner * uv;
    vec3 outColor = 0.4 * c1 + 0.3 * c2 + 0.2 * vec3(c3, c4.z) + 0.1 * vec3(c5, grown4[3].w);
    gl_FragColor = vec4(clamp(outColor, 0.0, 1.0), 1.0);
}
