// exercises: GLSL 1.10 compound assignment with matrices: v *= m (v = v * m, the row-vector product), m *= n (m = m * n), m /= s, m += s, m -= n, unary minus and ++/-- on a matrix, matrix / matrix (component-wise)
#version 110

uniform float angle;

varying vec3 color;
varying vec2 uv;

void main()
{
    float c = cos(angle);
    float s = sin(angle);
    mat3 rot = mat3(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0);
    mat3 shear = mat3(1.0, 0.0, 0.0, 0.3, 1.0, 0.0, 0.0, 0.0, 1.0);

    vec3 v = color;
    v *= rot;                           // v = v * rot (the transposed rotation)
    mat3 m = rot;
    m *= shear;                         // m = rot * shear, not shear * rot
    vec3 w = m * color;

    mat2 a = mat2(0.8, 0.2, 0.4, 0.6);
    a /= 2.0;
    a += 0.1;                           // adds to every component
    a -= mat2(0.05);
    mat2 b = -a;
    b++;                                // every component + 1
    mat2 ratio = mat2(1.0, 2.0, 3.0, 4.0) / mat2(2.0, 4.0, 4.0, 8.0);   // component-wise: 0.5, 0.5, 0.75, 0.5
    vec2 p = a * uv + b * vec2(0.2) + ratio[1] * 0.2;

    vec3 outColor = 0.4 * abs(v) + 0.4 * abs(w) + 0.2 * vec3(p, ratio[0].y);
    gl_FragColor = vec4(clamp(outColor, 0.0, 1.0), 1.0);
}
