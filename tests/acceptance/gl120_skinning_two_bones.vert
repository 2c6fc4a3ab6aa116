// exercises: GLSL 1.20 linear blend skinning with a uniform mat4 bone array, a per-vertex blend weight from a float attribute, weighted sum of transformed positions and normals (mat3 of a mat4), const int array size
#version 120

const int BONES = 2;

uniform mat4 bones[BONES];
uniform mat4 mvp;

attribute vec4 position;
attribute vec3 normal;
attribute vec4 color;

varying vec3 vNormal;
varying vec4 vColor;

void main()
{
    float w = clamp(color.r, 0.0, 1.0);                 // the blend weight, carried in the colour stream
    float weights[BONES] = float[BONES](w, 1.0 - w);
    vec4 p = vec4(0.0);
    vec3 n = vec3(0.0);
    for (int i = 0; i < BONES; i++) {
        p += weights[i] * (bones[i] * position);
        n += weights[i] * (mat3(bones[i]) * normal);
    }
    vNormal = normalize(n + vec3(0.0, 0.0, 0.01)) * 0.5 + 0.5;
    vColor = color;
    gl_Position = mvp * vec4(p.xyz, 1.0);
}
