// exercises: GLSL 1.30 full 32-bit hexadecimal literals: 0xffffffffu as all ones, 0x80000000u as the top bit, 0xFFFFFFFF as a signed int (-1), masks 0xff00ff00u applied to a cell pattern
// pending: E0010 GLSL syntax error: invalid int literal (0xFFFFFFFF as an int)
#version 130

in vec2 uv;
out vec4 fragColor;

void main()
{
    uint ones = 0xffffffffu;
    uint top = 0x80000000u;
    int minusOne = 0xFFFFFFFF;
    uint cell = uint(uv.x * 16.0) | (uint(uv.y * 16.0) << 8);
    uint masked = (cell * 0x01010101u) & 0xff00ff00u;
    vec3 col;
    col.r = float((ones >> 28) & (cell & 15u)) / 15.0;
    col.g = float((masked >> 8) & 255u) / 255.0;
    col.b = (top >> 31) == 1u && minusOne == -1 ? 0.3 + 0.4 * uv.y : 1.0;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
