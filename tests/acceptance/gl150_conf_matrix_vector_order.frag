// exercises: GLSL 1.50 matrix * vector (columns weighted by the vector) against vector * matrix (dot with each column, i.e. transpose(m) * v), for mat2/mat3/mat4 and non-square mat3x2 * vec3 -> vec2 and vec2 * mat3x2 -> vec3, matrix * matrix order, v * m * m chains
#version 150

in vec2 uv;
out vec4 fragColor;

void main()
{
    mat3 m = mat3(0.9, 0.1, 0.0,
                  0.2, 0.6, 0.2,
                  0.0, 0.3, 0.7);
    vec3 v = vec3(uv, 1.0 - uv.x);
    vec3 mv = m * v;
    vec3 vm = v * m;
    vec3 tr = transpose(m) * v;              // equals vm
    mat2 r = mat2(0.8, 0.6, -0.6, 0.8);      // rotation, columns (0.8, 0.6), (-0.6, 0.8)
    vec2 rv = r * uv;
    vec2 vr = uv * r;
    mat3x2 ns = mat3x2(0.5, 0.1, 0.2, 0.4, 0.1, 0.3);
    vec2 nsv = ns * v;                       // mat3x2 * vec3 -> vec2
    vec3 vns = uv * ns;                      // vec2 * mat3x2 -> vec3
    mat4 a = mat4(1.0);
    a[3] = vec4(0.1, 0.2, 0.0, 1.0);         // a translation
    mat4 b = mat4(0.5);
    b[3][3] = 1.0;
    vec4 ab = a * b * vec4(v, 1.0);          // scale, then translate
    vec4 ba = vec4(v, 1.0) * a * b;

    vec3 col;
    col.r = mv.x * 0.5 + vm.x * 0.3 + 0.5 * abs(vm.y - tr.y) + 0.2 * rv.y;
    col.g = 0.4 * (vr.x + 0.6) + 0.4 * nsv.y + 0.2 * ab.y;
    col.b = 0.4 * vns.z + 0.3 * vns.x + 0.4 * ba.w * ba.x;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
