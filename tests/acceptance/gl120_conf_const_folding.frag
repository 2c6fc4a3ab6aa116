// exercises: GLSL 1.20 constant expressions folding built-in calls (const float x = sqrt(2.0), pow, exp2, max, clamp, dot, length, normalize, cross of constant vectors, radians/sin/cos), const vectors and matrices with swizzles and indexing, a const int array size from a folded expression, const used in a loop bound
#version 120

uniform sampler2D tex;
varying vec2 uv;

const float ROOT2 = sqrt(2.0);
const float P = pow(2.0, 3.0) / exp2(3.0);           // 1.0
const vec3 AXIS = normalize(vec3(1.0, 2.0, 2.0));     // (1, 2, 2) / 3
const vec3 SIDE = cross(vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0));  // (0, 0, 1)
const float LEN = length(vec2(3.0, 4.0));             // 5.0
const float ANG = radians(60.0);
const vec2 ROT = vec2(cos(ANG), sin(ANG));            // (0.5, 0.866)
const mat2 M = mat2(ROT, -ROT.y, ROT.x);
const int TAPS = int(clamp(LEN, 0.0, 3.0));           // 3
const float W = 1.0 / float(TAPS);
const float DOT = dot(AXIS, SIDE) + max(0.25, 0.125); // 2/3 + 0.25

void main()
{
    vec3 acc = vec3(0.0);
    float kernel[TAPS];
    for (int i = 0; i < TAPS; i++) {
        kernel[i] = W;
        vec2 o = M * vec2(float(i - 1) * 0.02, 0.0);
        acc += texture2D(tex, uv + o).rgb * kernel[i];
    }
    vec3 col = acc * 0.7 * P + vec3(ROOT2 - 1.0, DOT - 0.5, AXIS.z) * 0.3 * vec3(uv, 1.0);
    col.b *= M[1][1] + SIDE.z * 0.1;
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
