// exercises: GLSL 1.10 #error inside groups that are not taken (#if 0, an #ifdef of an undefined name, the #else of a true #if), a skipped group holding text that is not valid GLSL, nested skipped groups with their own #if/#endif, #ifndef taken
#version 110

#define FEATURE 1

#if 0
#error this group is skipped
this is not GLSL at all { ( ;
#if 1
#error nested skipped
#endif
#endif

#ifdef NOT_DEFINED_ANYWHERE
#error not defined, not taken
#endif

#if FEATURE
#define PATH 1
#else
#error the else of a taken if
#endif

#ifndef PATH
#error PATH is defined above
#endif

uniform sampler2D tex;
varying vec2 uv;

void main()
{
    vec3 col = texture2D(tex, uv).bgr;
#if PATH == 1
    col = col * 0.8 + vec3(0.2 * uv.y);
#else
#error not taken either
#endif
    gl_FragColor = vec4(col, 1.0);
}
