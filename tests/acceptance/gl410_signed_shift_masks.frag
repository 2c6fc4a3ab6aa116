// exercises: #version 410 core signed integer operators: arithmetic >> on negative ints (sign-extending), << on small values, ~ on int, & | ^ with negative operands, abs() and sign() on int, unary minus, ivec2 component-wise shifts by an ivec2
#version 410 core
uniform sampler2D baseMap;

in vec2 vUv;
out vec4 FragColor;

void main()
{
    ivec2 cell = ivec2(vUv * 16.0) - 8;            // -7 .. 7
    int a = cell.x * 37 - 100;                     // negative range
    int shifted = a >> 2;                           // floor division by 4
    int back = (shifted << 2) - a;                  // -3 .. 0
    int inverted = ~cell.y;                         // -cell.y - 1
    int mixed = (a & 0xF) | (cell.y ^ -4);
    ivec2 sh = (cell + 8) >> ivec2(1, 2);
    vec3 base = texture(baseMap, vUv).rgb;
    vec3 bits = vec3(float(-back) / 3.0, float(inverted + 8) / 16.0, float(abs(mixed) % 16) / 15.0);
    vec2 s = vec2(sh) / vec2(8.0, 4.0) + vec2(sign(cell)) * 0.1;
    FragColor = vec4(mix(base, bits, 0.35) + vec3(s, float(shifted) / 400.0) * 0.2, 1.0);
}
