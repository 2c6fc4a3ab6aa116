// exercises: GLSL 1.40 chained assignments through swizzles and elements (v.x = w.y = s, a = b += c, m[0][1] = v.z = ...), the value of an assignment expression used as an operand, assignment inside a condition
#version 140

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec4 v = vec4(0.0);
    vec3 w = vec3(0.0);
    v.x = w.y = uv.x;
    float a, b = 0.1;
    a = b += uv.y;                       // both 0.1 + uv.y
    mat2 m = mat2(0.0);
    m[0][1] = v.z = 0.5 * uv.y;
    float c;
    float sum = (c = 0.25) + c;          // 0.5
    float d;
    if ((d = uv.x * uv.y) > 0.25)
        d *= 0.5;
    vec3 col = vec3(v.x * 0.5 + w.y * 0.3, a * 0.5 + b * 0.3, m[0][1] + v.z + sum * 0.2 + d * 0.3);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
