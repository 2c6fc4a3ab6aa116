// exercises: GLSL 1.10 literals: floats as 1.0, 1., .5, 5e-1, 2.5E+0, 1e1; decimal, octal (017) and hexadecimal (0x1F, 0XA) int literals; true/false; negative literals via unary minus; const globals initialised from literals
#version 110

const float ONE = 1.;
const float HALF = .5;
const float ALSO_HALF = 5e-1;
const float TWO_AND_HALF = 2.5E+0;
const float TEN = 1e1;
const int OCTAL = 017;          // 15
const int HEX = 0x1F;           // 31
const int HEX_UPPER = 0XA;      // 10
const bool YES = true;

varying vec2 uv;
varying vec3 color;

void main()
{
    float fromInts = float(OCTAL + HEX + HEX_UPPER) / 56.0;    // 1.0
    float k = HALF + ALSO_HALF - ONE;                           // 0.0
    float scale = TWO_AND_HALF / TEN;                           // 0.25
    vec3 c = color * (ONE - scale) + vec3(uv, -(-0.25)) * scale;
    if (YES != false)
        c *= fromInts;
    gl_FragColor = vec4(c + vec3(k), 1.0);
}
