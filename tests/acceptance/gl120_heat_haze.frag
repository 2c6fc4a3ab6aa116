// exercises: GLSL 1.20 heat-haze refraction post effect: a distortion texture scrolled by a time uniform, its red/green channels as a signed offset, a mask that fades the effect toward the top, texture2D in uniform control flow
#version 120

uniform sampler2D sceneColor;
uniform sampler2D distortion;
uniform float time;
uniform float strength;

varying vec2 uv;

void main()
{
    float t = mod(time, 8.0);
    vec2 noise = texture2D(distortion, uv * 0.5 + vec2(0.0, t * 0.05)).rg * 2.0 - 1.0;
    float mask = 1.0 - smoothstep(0.2, 0.9, uv.y);
    vec2 offset = noise * 0.008 * strength * mask;
    vec3 c = texture2D(sceneColor, uv + offset).rgb;
    gl_FragColor = vec4(c, 1.0);
}
