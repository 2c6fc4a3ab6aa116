// exercises: GLSL 1.30 predefined macros __LINE__, __FILE__ and __VERSION__ used as int constants, #line N and #line N M renumbering the next line and setting the source string number, __LINE__ inside a macro body expanding at the use site
#version 130

in vec2 uv;
out vec4 fragColor;

#define HERE __LINE__
const int version = __VERSION__;        // 130
const int file0 = __FILE__;             // 0 before any #line
#line 100
const int line100 = __LINE__;           // 100
#line 200 7
const int line200 = __LINE__;           // 200
const int file7 = __FILE__;             // 7
const int here = HERE;                  // 202: where HERE is used

void main()
{
    bool ok = version == 130 && file0 == 0 && line100 == 100 && line200 == 200 && file7 == 7 && here == 202;
    vec3 col = vec3(uv, float(line200 - line100) / 200.0 + 0.2 * uv.x);
    fragColor = vec4(ok ? col : vec3(1.0, 0.0, 1.0), 1.0);
}
