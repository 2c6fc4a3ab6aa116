// exercises: GLSL 1.20 night-vision post effect: luminance amplified with a gain curve, green phosphor tint, a circular goggle mask by smoothstep on distance, horizontal scan-line modulation with cos of a small argument, texture2D in uniform control flow
#version 120

uniform sampler2D scene;
uniform float gain;

varying vec2 uv;

void main()
{
    vec3 c = texture2D(scene, uv).rgb;
    float l = dot(c, vec3(0.3, 0.59, 0.11));
    l = 1.0 - exp(-l * (1.0 + 3.0 * gain));
    float scan = 0.85 + 0.15 * cos(uv.y * 40.0);
    vec2 d = (uv - 0.5) * vec2(1.0, 1.2);
    float mask = 1.0 - smoothstep(0.35, 0.45, length(d));
    gl_FragColor = vec4(vec3(0.1, 0.95, 0.2) * l * scan * mask, 1.0);
}
