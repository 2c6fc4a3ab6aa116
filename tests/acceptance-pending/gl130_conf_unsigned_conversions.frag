// exercises: GLSL 1.30 conversions that keep the bit pattern between int and uint: uint(-1) == 4294967295u, int(3000000000u) is negative, unary minus on a uint (-1u wraps), ~0u, uint(float) of a value above 2^31, float(uint) of a large value, right shifts telling the cases apart
// pending: E0301 validation failed: Operation Negate can't work with [23] (unary minus on a uint, -uint(x), which GLSL defines as wrapping)
#version 130

in vec2 uv;
out vec4 fragColor;

void main()
{
    int cell = int(uv.x * 8.0);                     // 0..7
    uint fromNeg = uint(-1 - cell);                 // 4294967295 - cell
    int fromBig = int(3000000000u + uint(cell));    // negative
    uint negU = -uint(cell + 1);                    // 2^32 - (cell + 1)
    uint allOnes = ~0u;
    uint fromFloat = uint(3.0e9 + uv.y * 1.0e8);    // 3.0e9 .. 3.1e9
    float back = float(fromFloat) / 1.0e9;           // ~3.0..3.1
    vec3 col;
    col.r = float(fromNeg >> 28) / 15.0 * 0.4 + float(fromNeg & 7u) / 7.0 * 0.4;
    col.g = (fromBig < 0 ? 0.3 : 0.0) + float(negU & 7u) / 7.0 * 0.4 + float(allOnes >> 31) * 0.2;
    col.b = (back - 3.0) * 5.0 + float(fromFloat >> 30) * 0.1;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
