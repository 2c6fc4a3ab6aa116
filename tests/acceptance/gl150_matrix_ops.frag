// exercises: GLSL 1.50 matrix operators: mat2x2/mat3x3/mat4x4 spellings, matrix * matrix, compound *= += -= /= with matrices and scalars, unary minus on a matrix, ++ on a matrix, matrix == and !=, column assignment, a 2D affine transform chain in mat3 (translate * rotate * scale)
#version 150

uniform float angle;
uniform vec2 offset;

in vec2 uv;
out vec4 fragColor;

void main()
{
    float c = cos(angle), s = sin(angle);
    mat3x3 rotate = mat3x3(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0);
    mat3 translate = mat3(1.0);
    translate[2] = vec3(offset - 0.5, 1.0);
    mat3 scale = mat3(1.5, 0.0, 0.0, 0.0, 0.8, 0.0, 0.0, 0.0, 1.0);
    mat3 xf = translate * rotate * scale;
    vec2 p = (xf * vec3(uv, 1.0)).xy;

    mat2x2 a = mat2x2(0.5, 0.1, 0.2, 0.4);
    mat2 b = a;
    b *= 2.0;
    b += mat2(0.1);
    b -= a * 0.5;
    b /= 2.0;
    mat2 neg = -b;
    mat2 inc = a;
    inc++;
    mat4x4 m4 = mat4x4(1.0);
    m4 *= mat4(mat3(0.9));
    bool same = (a == mat2(0.5, 0.1, 0.2, 0.4));
    bool diff = (b != a);
    vec2 q = b * p + neg * vec2(0.1) + inc[1] * 0.1;
    float checker = smoothstep(-0.2, 0.2, sin(q.x * 12.0) * sin(q.y * 12.0));
    vec3 col = vec3(checker * 0.6 + 0.2, fract(q * 0.5) * 0.5) * m4[0][0];
    if (same && diff)
        col += 0.1;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
