// exercises: GLSL 1.10 geometric built-ins on vec2 and vec4 and the float forms of length and distance: length(float), distance(float, float), reflect/refract/faceforward on vec2, normalize/length/distance/dot on vec4
#version 110

uniform float eta;

varying vec2 uv;
varying vec4 params;

void main()
{
    float x = uv.x - 0.55;
    float len = length(x);                          // |x|
    float dist = distance(uv.x, uv.y);              // |x - y|

    vec2 i2 = normalize(vec2(uv.x - 0.5, -1.0));
    vec2 r2 = reflect(i2, vec2(0.0, 1.0));
    vec2 t2 = refract(i2, vec2(0.0, 1.0), 0.6 + 0.3 * eta);
    vec2 f2 = faceforward(vec2(0.0, 1.0), i2, vec2(0.0, 1.0));

    vec4 p = params + 0.1;
    float l4 = length(p) * 0.25;
    float d4 = distance(p, vec4(0.5)) * 0.5;
    vec4 n4 = normalize(p);
    float dp = dot(n4, vec4(0.5));

    vec3 c = vec3(len + dist * 0.5, dp * 0.5, l4) * 0.4
           + vec3(abs(r2.x + t2.x), f2.y * 0.5 + 0.5, abs(t2.y)) * 0.3 + vec3(n4.x, n4.y, d4) * 0.3;
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
