// exercises: GLSL 1.50 flat integer inputs (int, ivec2, uint: from the provoking vertex, constant over each triangle) in integer arithmetic, a switch on the flat int, mixed with a smooth vec2
#version 150

flat in int cell;
flat in ivec2 cellXY;
flat in uint parity;
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 base;
    switch (cell % 3) {
    case 0: base = vec3(0.8, 0.3, 0.2); break;
    case 1: base = vec3(0.2, 0.7, 0.3); break;
    default: base = vec3(0.2, 0.3, 0.8); break;
    }
    vec3 col = base * 0.6 + vec3(float(cellXY.x) / 4.0, float(cellXY.y) / 4.0, float(parity)) * 0.2 + vec3(uv, 0.0) * 0.2;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
