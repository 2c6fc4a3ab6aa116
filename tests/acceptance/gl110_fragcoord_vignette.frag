// exercises: GLSL 1.10 gl_FragCoord (window position, bottom-left origin) divided by a viewport-size uniform for a screen-space vignette and a vertical gradient, gl_FragCoord.z and .w
#version 110

uniform vec2 resolution;
uniform sampler2D scene;

varying vec2 uv;

void main()
{
    vec2 screen = gl_FragCoord.xy / resolution;      // 0..1 across the frame, y up
    vec3 c = texture2D(scene, uv).rgb;
    float r = length(screen - vec2(0.5));
    float vignette = 1.0 - smoothstep(0.25, 0.75, r);
    vec3 sky = mix(vec3(0.2, 0.25, 0.4), vec3(0.9, 0.8, 0.6), screen.y);
    float depth = gl_FragCoord.z;                    // 0..1
    float invW = gl_FragCoord.w;                     // 1 / clip w (1 for a flat quad)
    gl_FragColor = vec4(mix(sky, c, 0.6) * vignette + 0.1 * vec3(depth, invW * 0.5, 0.0), 1.0);
}
