// exercises: GLSL 1.10 preprocessor in a vertex shader: feature macros tested with `defined NAME` without parentheses, #if !defined, ||, &&, comparison and arithmetic in #if, nested #ifdef, a function-like macro spanning an expression, #error and #extension inside a branch not taken
#version 110

#define USE_SKINNING 0
#define USE_NORMALS
#define MAX_OFFSET 3
#define SCALE_POS(p, s) ((p) * (s))

#if defined USE_NORMALS && !defined USE_TANGENTS
#define LIGHT_MODE 1
#elif defined USE_TANGENTS || MAX_OFFSET * 2 > 10
#define LIGHT_MODE 2
#else
#define LIGHT_MODE 0
#endif

#if USE_SKINNING
#extension GL_ARB_vertex_blend : require
#error skinning is not available here
#endif

uniform mat4 mvp;
uniform vec3 lightDir;

attribute vec3 position;
attribute vec3 normal;

varying vec3 vColor;

void main()
{
    vec3 c = vec3(0.5);
#ifdef USE_NORMALS
#  if LIGHT_MODE == 1
    c = vec3(0.2) + vec3(0.8) * max(dot(normal, normalize(lightDir + vec3(0.0, 0.0, 1.0))), 0.0);
#  else
    c = normal * 0.5 + 0.5;
#  endif
#endif
    vColor = c * (float(MAX_OFFSET) / 4.0) + position * 0.1 + 0.1;
    gl_Position = mvp * vec4(SCALE_POS(position, 0.95), 1.0);
}
