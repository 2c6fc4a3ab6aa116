// exercises: GLSL 1.20 a centroid varying on the fragment side (matching the vertex stage) next to plain varyings, texture2D on a centroid coordinate
#version 120

uniform sampler2D atlas;

centroid varying vec2 vUv;
varying vec3 vNormal;
varying float vDepth;

void main()
{
    vec3 c = texture2D(atlas, vUv).rgb;
    gl_FragColor = vec4(c * (0.5 + 0.5 * vNormal.z) + vec3(0.1 * vDepth), 1.0);
}
