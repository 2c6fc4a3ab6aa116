// exercises: ES 1.00 integer arithmetic emulated in float-backed ints: int and ivec + - * /, integer division truncating positive operands, int() of float (truncation) and float() of int, bool() and int() of bool, ivec3 from vec3, ivec swizzles, modulo emulated with a - (a / b) * b
#version 100
precision mediump float;
precision mediump int;

uniform int u_cells;
uniform sampler2D u_tex;

varying vec2 v_uv;

int imod(int a, int b) { return a - (a / b) * b; }

void main()
{
    int n = u_cells * 4 + 2;            // 6..14
    ivec2 cell = ivec2(v_uv * float(n));
    ivec2 half_ = cell / 2;
    ivec3 c3 = ivec3(vec3(v_uv, 0.5) * 7.9);
    int sum = cell.x + cell.y * 3 - half_.x;
    int parity = imod(cell.x + cell.y, 2);
    bool odd = bool(parity);
    int oddI = int(odd);
    ivec2 sw = c3.zy * 2 - ivec2(1);
    float fs = float(imod(sum, 5)) / 4.0;
    vec3 base = texture2D(u_tex, v_uv).rgb;
    vec3 c = base * (0.6 + 0.4 * float(oddI));
    c += vec3(fs, float(sw.x) / 16.0, float(c3.x) / 8.0) * 0.3;
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
