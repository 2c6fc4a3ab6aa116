// exercises: GLSL 1.10 global const initialisers built from earlier consts, global non-const variables with constant initialisers modified in main and in helpers (module-scope private state), a global without an initialiser written before it is read, const struct-free vec/mat globals, global arrays filled at run time
#version 110

uniform sampler2D tex;
varying vec2 uv;

const float A = 0.25;
const float B = A * 2.0;
const vec2 C = vec2(A, B) + 0.125;
const mat2 ROT = mat2(0.0, 1.0, -1.0, 0.0);
float state = B;                // non-const, initialised
vec3 acc;                       // written before read
float table[4];

void advance(float k)
{
    state = state * 0.5 + k;
}

void main()
{
    acc = vec3(0.0);
    for (int i = 0; i < 4; i++)
        table[i] = float(i) * A;
    advance(uv.x * 0.5);
    advance(uv.y * 0.25);
    vec2 r = ROT * (uv - 0.5);
    acc = texture2D(tex, uv).rgb * 0.5 + vec3(state * 0.6, C.x + r.x * 0.3, table[3] * 0.3 + r.y * 0.2);
    gl_FragColor = vec4(clamp(acc, 0.0, 1.0), 1.0);
}
