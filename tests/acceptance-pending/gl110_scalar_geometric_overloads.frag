// exercises: GLSL 1.10 the genType scalar (float) and vec2/vec4 overloads of the geometric built-ins: length(float), distance(float, float), dot(float, float), normalize(float) (its sign), faceforward, reflect and refract on floats and vec2, normalize/length/distance on vec4
// pending: E0300 the float (genType scalar) overloads of dot, normalize, faceforward, reflect and refract reach naga, whose WGSL forms take vectors only: Can't resolve type: BuiltinArgumentsInvalid("Dot") (length and distance on floats pass)
#version 110

uniform float eta;

varying vec2 uv;
varying vec4 params;

void main()
{
    float x = uv.x - 0.55;
    float len = length(x);                          // |x|
    float dist = distance(uv.x, uv.y);              // |x - y|
    float d = dot(uv.x, uv.y);                      // x * y
    float n = normalize(x + 0.001 * sign(x + 0.0001) + 0.0001) * 0.5 + 0.5;   // the sign of x, as 0 or 1
    float ff = faceforward(1.0, x, -1.0) * 0.25 + 0.5;                         // 1 if -1 * x < 0
    float r = reflect(0.6, 1.0) * 0.5 + 0.5;        // 0.6 - 2 * 0.6 = -0.6 -> 0.2
    float t = refract(-1.0, 1.0, 0.5 + 0.25 * eta) * -0.5;                   // straight through: -1

    vec2 i2 = normalize(vec2(uv.x - 0.5, -1.0));
    vec2 r2 = reflect(i2, vec2(0.0, 1.0));
    vec2 t2 = refract(i2, vec2(0.0, 1.0), 0.8);
    vec2 f2 = faceforward(vec2(0.0, 1.0), i2, vec2(0.0, 1.0));

    vec4 p = params + 0.1;
    float l4 = length(p) * 0.25;
    float d4 = distance(p, vec4(0.5)) * 0.5;
    vec4 n4 = normalize(p);

    vec3 c = vec3(len + dist * 0.5, d, n) * 0.3 + vec3(ff, r, t) * 0.2
           + vec3(abs(r2.x + t2.x), f2.y * 0.5 + 0.5, l4) * 0.2 + vec3(n4.x, n4.y, d4) * 0.2;
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
