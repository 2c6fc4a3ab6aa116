// exercises: GLSL 1.30 predefined macros __FILE__ and __VERSION__ as int constants, #line N M changing the source string number that __FILE__ gives (0 before it, then 3, then 5), __VERSION__ tested in #if, GL_compatibility_profile-free desktop macros only
#version 130

in vec2 uv;
out vec4 fragColor;

const int version = __VERSION__;        // 130
const int file0 = __FILE__;             // 0 before any #line
#line 40 3
const int file3 = __FILE__;             // 3
#line 80 5
const int file5 = __FILE__;             // 5

#if __VERSION__ == 130
#define RIGHT_VERSION 1
#else
#define RIGHT_VERSION 0
#endif

void main()
{
    bool ok = version == 130 && file0 == 0 && file3 == 3 && file5 == 5 && RIGHT_VERSION == 1;
    vec3 col = vec3(uv, float(file3 + file5) / 16.0 + 0.2 * uv.x);
    fragColor = vec4(ok ? col : vec3(1.0, 0.0, 1.0), 1.0);
}
