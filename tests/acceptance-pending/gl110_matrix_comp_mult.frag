// exercises: GLSL 1.10 matrixCompMult on mat2 and mat3 (component-wise product, not the linear-algebra one), compared against the * product
// pending: E0300 matrixCompMult is not translated: Unknown function 'matrixCompMult'
#version 110

uniform float weight;

varying vec3 color;
varying vec2 uv;

void main()
{
    mat3 a = mat3(vec3(0.9, 0.1, 0.2), vec3(0.2, 0.8, 0.1), vec3(0.1, 0.3, 0.7));
    mat3 mask = mat3(1.0, 0.5, 0.5, 0.5, 1.0, 0.5, 0.5, 0.5, 1.0);
    mat3 cw = matrixCompMult(a, mask);
    mat2 r = matrixCompMult(mat2(uv, uv.yx), mat2(0.5, 1.0, 1.0, 0.5));
    vec3 c = cw * color * (0.7 + 0.3 * weight) + 0.15 * vec3(r[0], r[1].x);
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
