// exercises: GLSL 1.10 comma operator: sequence expressions in for-loop init and increment, assignment statements whose right-hand side is a comma expression (its value is the right operand, the left side effect happens first), a comma expression's value passed on to a function
#version 110

uniform sampler2D tex;
varying vec2 uv;

float twice(float v) { return 2.0 * v; }

void main()
{
    float s = 0.0;
    float w = 0.0;
    int i, j;
    for (i = 0, j = 4; i < 4; i++, j--) {
        s += float(j) * 0.05;
        w += 1.0;
    }
    float t = 0.0;
    float k;
    k = (t = uv.x, t * 0.5 + uv.y * 0.25);
    float d;
    d = (t = t + 0.1, twice(t));
    vec4 texel = texture2D(tex, uv);
    vec3 col = texel.rgb * 0.5 + vec3(s * 0.5, k, d * 0.25) * 0.5;
    col *= w / 4.0;
    gl_FragColor = vec4(col, 1.0);
}
