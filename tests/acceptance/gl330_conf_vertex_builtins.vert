// exercises: GLSL 3.30 built-in functions in the vertex stage on attribute values: sin/cos of small angles, pow/exp2/log2 of positive values, clamp/mix/smoothstep, normalize/reflect/cross on the normal and tangent, floatBitsToUint in a vertex, results passed on as smooth outputs
#version 330 core

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 tangent;
layout(location = 3) in vec2 texcoord;

uniform mat4 modelViewProjection;

out vec3 vTrig;
out vec3 vExp;
out vec3 vGeom;

void main()
{
    vec2 t = texcoord;
    vTrig = vec3(sin(t.x * 1.5), cos(t.y * 1.5), atan(t.y + 0.1, t.x + 0.1)) * 0.5 + 0.25;
    vExp = vec3(pow(t.x + 0.1, 2.2), exp2(-t.y), log2(t.x + 1.0)) * 0.8
         + vec3(smoothstep(0.2, 0.8, t.y), mix(0.1, 0.9, t.x), clamp(t.x - t.y, 0.0, 1.0)) * 0.2;
    vec3 n = normalize(normal + vec3(t - 0.5, 0.0));
    vec3 r = reflect(normalize(vec3(t - 0.5, -1.0)), n);
    vec3 b = cross(n, normalize(tangent.xyz + vec3(0.0, 0.1, 0.0))) * tangent.w;
    float bits = float(floatBitsToUint(1.0) >> 23) / 254.0;    // 127 / 254
    vGeom = (r * 0.5 + 0.5) * 0.5 + (b * 0.5 + 0.5) * 0.3 + vec3(bits * 0.2);
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
