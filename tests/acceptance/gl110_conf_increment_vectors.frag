// exercises: GLSL 1.10 pre/post increment and decrement on floats, vec2/vec3/vec4 (component-wise by 1.0), on a swizzle-free vector component v.y++, on matrix columns m[1]++ and matrix elements m[0][1]--, the value of a post-increment is the old value and of a pre-increment the new one, whole-matrix ++
#version 110

uniform float scale;
varying vec2 uv;

void main()
{
    vec2 p = uv;
    vec2 oldP = p++;          // old value, p now uv + 1
    vec2 newP = ++p;          // uv + 2
    vec3 q = vec3(uv, scale);
    q--;                      // uv - 1, scale - 1
    vec4 r = vec4(0.5);
    r.y++;
    --r.z;
    float f = uv.x;
    float g = f++ + ++f;      // uv.x + (uv.x + 2.0)

    mat2 m = mat2(uv.x, uv.y, 0.25, 0.75);
    m[1]++;                   // second column + 1
    m[0][1]--;                // element (column 0, row 1) - 1
    mat2 n = m;
    n++;                      // every element + 1

    vec3 col;
    col.r = clamp(oldP.x * 0.5 + (newP.x - 2.0) * 0.5 + (q.z + 1.0 - scale), 0.0, 1.0);
    col.g = clamp((q.y + 1.0) * 0.6 + (r.y - 1.5) + (r.z + 0.5) + g * 0.1, 0.0, 1.0);
    col.b = clamp((m[1][0] - 1.0) * 0.5 + (m[0][1] + 1.0) * 0.5 + (n[1][1] - 2.75) + r.w * 0.2, 0.0, 1.0);
    gl_FragColor = vec4(col, 1.0);
}
