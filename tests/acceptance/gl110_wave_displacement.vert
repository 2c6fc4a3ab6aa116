// exercises: GLSL 1.10 vertex animation: a travelling sine wave displacing the plane along its normal, the analytic normal from the wave's derivative, uniform time/amplitude, attribute vec3 position/normal, varying outputs
#version 110

uniform mat4 modelViewProjection;
uniform float time;
uniform float amplitude;

attribute vec3 position;
attribute vec3 normal;
attribute vec2 texcoord;

varying vec3 vNormal;
varying vec2 vUv;
varying float vHeight;

void main()
{
    float t = mod(time, 6.2831853);
    float k = 5.0;
    float phase = position.x * k + t;
    float h = sin(phase) * amplitude * 0.1;
    vec3 p = position + normal * h;
    float dhdx = cos(phase) * amplitude * 0.1 * k;
    vNormal = normalize(vec3(-dhdx, 0.0, 1.0)) * 0.5 + 0.5;
    vUv = texcoord;
    vHeight = h * 5.0 + 0.5;
    gl_Position = modelViewProjection * vec4(p, 1.0);
}
