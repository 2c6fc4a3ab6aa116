// exercises: GLSL 1.10 a screen-space texture lookup (a light-accumulation or SSAO buffer read at gl_FragCoord.xy / resolution, bottom-left origin on both), combined with a surface texture on interpolated coordinates
#version 110

uniform sampler2D lightBuffer;
uniform sampler2D albedo;
uniform vec2 resolution;

varying vec2 uv;

void main()
{
    vec2 screenUv = gl_FragCoord.xy / resolution;
    vec3 light = texture2D(lightBuffer, screenUv).rgb;
    vec3 base = texture2D(albedo, uv).rgb;
    gl_FragColor = vec4(base * (0.3 + 0.7 * light), 1.0);
}
