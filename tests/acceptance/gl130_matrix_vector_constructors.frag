// exercises: GLSL 1.30 constructor corner cases: vec4 from a mat2 (column-major components), mat3 from components spread across vec2/float/vec4/vec2 arguments (columns straddled), mat2x3 from a mat3x2 (shared elements kept, the rest from the identity), mat4 from a mat2, bvec2 from an ivec2, ivec2 from negative floats (truncation towards zero)
#version 130
in vec2 uv;
out vec4 fragColor;
void main()
{
    mat2 m2 = mat2(0.1, 0.2, 0.3, 0.4);
    vec4 fromMat = vec4(m2);
    mat3 mixed = mat3(vec2(0.1, 0.2), 0.3, vec4(0.4, 0.5, 0.6, 0.7), vec2(0.8, 0.9));
    mat3x2 a = mat3x2(0.1, 0.2, 0.3, 0.4, 0.5, 0.6);
    mat2x3 b = mat2x3(a);
    mat4 big = mat4(m2);
    bvec2 bb = bvec2(ivec2(0, int(uv.x * 3.0) + 1));
    ivec2 iv = ivec2(vec2(-1.7, 1.7) * (0.5 + uv.y));
    vec3 c = fromMat.xyz * 0.5 + vec3(mixed[1][1], mixed[2][0], mixed[1][2]) * 0.3;
    c += vec3(b[1][2], b[0][1], big[3][3] * 0.1) * 0.3 + vec3(bb, 0.0) * 0.1 + vec3(iv, 0.0) * 0.05 + 0.1;
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
