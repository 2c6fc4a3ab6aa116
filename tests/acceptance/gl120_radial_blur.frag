// exercises: GLSL 1.20 radial (zoom) blur post effect: a constant 8-tap loop toward a centre uniform, decaying weights, float loop counter converted from int, texture2D in uniform control flow, output through gl_FragData[0]
#version 120

uniform sampler2D scene;
uniform vec2 center;
uniform float strength;

varying vec2 uv;

const int SAMPLES = 8;

void main()
{
    vec2 dir = (center - uv) * 0.02 * strength;
    vec3 sum = vec3(0.0);
    float weight = 1.0;
    float norm = 0.0;
    for (int i = 0; i < SAMPLES; i++) {
        sum += texture2D(scene, uv + dir * float(i)).rgb * weight;
        norm += weight;
        weight *= 0.85;
    }
    gl_FragData[0] = vec4(sum / norm, 1.0);       // the single render target, as FBO code wrote it
}
