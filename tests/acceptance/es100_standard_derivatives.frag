// exercises: ES 1.00 #extension GL_OES_standard_derivatives with fwidth/dFdx/dFdy in uniform control flow (anti-aliased checkerboard and flat shading from derivatives, no W0030), precision mediump float
#version 100
#extension GL_OES_standard_derivatives : enable
precision mediump float;

uniform vec3 u_colorA;
uniform vec3 u_colorB;
uniform vec3 u_lightDir;
uniform float u_checks;

varying vec2 v_uv;
varying vec3 v_eyePos;

void main()
{
    vec2 p = v_uv * u_checks;
    vec2 w = fwidth(p);
    vec2 s = clamp((fract(p) - 0.5) / w + 0.5, 0.0, 1.0) * 2.0 - 1.0;
    float checker = 0.5 - 0.5 * s.x * s.y;

    vec3 n = normalize(cross(dFdx(v_eyePos), dFdy(v_eyePos)));
    float light = 0.3 + 0.7 * max(dot(n, normalize(u_lightDir)), 0.0);
    gl_FragColor = vec4(mix(u_colorA, u_colorB, checker) * light, 1.0);
}
