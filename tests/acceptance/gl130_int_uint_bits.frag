// exercises: GLSL 1.30 int to uint conversion keeping the bit pattern (uint(-1) is 0xFFFFFFFFu), uint wrap-around on subtraction (well defined for uint), >> on uint, & | on uvec2, uint(float) of positive values, ~ on uint
#version 130

in vec2 uv;
out vec4 fragColor;

void main()
{
    int cell = int(uv.x * 8.0);                     // 0..7
    uint allOnes = uint(-1);
    uint top = allOnes >> 28u;                      // 15
    uint wrapped = uint(cell) - 9u;                 // wraps below zero
    uint hiNibble = wrapped >> 28u;                 // 15 for every cell
    uint lowBits = wrapped & 7u;                    // (cell - 9) mod 8
    uvec2 v = uvec2(uv * 16.0);
    uvec2 mixBits = (v & uvec2(5u)) | (v >> 2u);
    uint inverted = ~uint(cell) & 7u;
    vec3 c = vec3(float(top) / 15.0 * 0.3 + float(lowBits) / 7.0 * 0.5,
                  float(hiNibble) / 15.0 * 0.2 + float(mixBits.x) / 15.0 * 0.5,
                  float(inverted) / 7.0 * 0.5 + float(mixBits.y) / 15.0 * 0.3);
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
