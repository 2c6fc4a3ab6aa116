// exercises: GLSL 1.20 built-in function calls in const initialisers (normalize, length, dot, sqrt, pow, radians, cos, max, clamp on constants, allowed from GLSL 1.20), const vec and mat globals, const arrays initialised from them
#version 120

const vec3 LIGHT = normalize(vec3(1.0, 2.0, 3.0));
const float LEN = length(vec2(3.0, 4.0));               // 5
const float SPREAD = cos(radians(60.0));                 // 0.5
const float BOOST = sqrt(pow(2.0, 2.0)) * 0.25;          // 0.5
const float FLOOR = max(dot(LIGHT, vec3(0.0, 0.0, 1.0)), 0.1);
const vec3 CLAMPED = clamp(vec3(-1.0, 0.5, 2.0), 0.0, 1.0);
const mat2 HALF = mat2(0.5);
const float RING[3] = float[3](LEN * 0.1, SPREAD, BOOST);

varying vec3 normal;
varying vec2 uv;

void main()
{
    vec3 n = normalize(normal - 0.5 + vec3(0.0, 0.0, 0.9));
    float d = max(dot(n, LIGHT), 0.0);
    vec2 p = HALF * uv;
    vec3 c = CLAMPED * 0.3 + vec3(d * RING[0] * 0.6, p * RING[1] + FLOOR * 0.2) * RING[2] * 2.0;
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
