// exercises: GLSL 1.10 comma operator: sequence expressions in for-loop init/increment, value of a comma expression is its right operand, comma inside parentheses vs argument separators, side effects evaluated left to right
// pending: E0300 GLSL error: Variable already declared: t (an assignment inside a parenthesised comma expression in an initialiser is taken for a declaration); also a parenthesised comma expression as one argument, twice((t += 0.1, t)), is taken as two arguments (Unknown function 'twice')
#version 110

uniform sampler2D tex;
varying vec2 uv;

float twice(float v) { return 2.0 * v; }

void main()
{
    float s = 0.0;
    float w = 0.0;
    int i, j;
    // two counters advanced by one comma expression
    for (i = 0, j = 4; i < 4; i++, j--) {
        s += float(j) * 0.05;
        w += 1.0;
    }
    // the value of (a, b) is b; a's side effect still happens first
    float t = 0.0;
    float k = (t = uv.x, t * 0.5 + uv.y * 0.25);
    // a parenthesised comma expression is one argument
    float d = twice((t += 0.1, t));
    vec4 texel = texture2D(tex, uv);
    vec3 col = texel.rgb * 0.5 + vec3(s * 0.5, k, d * 0.25) * 0.5;
    col *= w / 4.0;
    gl_FragColor = vec4(col, 1.0);
}
