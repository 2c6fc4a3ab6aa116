// exercises: GLSL 1.10 mix(genType, genType, float) and mix(genType, genType, genType), step(float, genType) and step(genType, genType), smoothstep(float, float, genType) and smoothstep(genType, genType, genType)
#version 110

uniform vec3 warm;
uniform vec3 cool;
uniform float edge;

varying vec2 uv;
varying vec3 n;

void main()
{
    float ramp = smoothstep(0.2, 0.8, uv.x);
    vec3 perChannel = smoothstep(vec3(0.1, 0.3, 0.5), vec3(0.6, 0.7, 0.9), n);
    vec3 band = step(edge, n) * 0.15;                        // scalar edge
    vec2 cut = step(vec2(0.3, 0.6), uv) * 0.1;               // vector edge

    vec3 color = mix(cool, warm, ramp);                      // scalar weight
    color = mix(color, perChannel, vec3(0.3, 0.4, 0.5));     // per-channel weight
    float fade = mix(0.6, 1.0, uv.y);
    gl_FragColor = vec4(color * fade + band + vec3(cut, 0.0), 1.0);
}
