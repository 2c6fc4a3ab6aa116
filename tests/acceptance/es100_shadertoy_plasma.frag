// exercises: ES 1.00 WebGL/Shadertoy-style full-screen effect: uniform vec2 uResolution and float uTime, gl_FragCoord / uResolution, aspect correction, a sine plasma on bounded arguments, cosine palette, vignette
#version 100
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 uResolution;
uniform float uTime;

vec3 palette(float t)
{
    vec3 a = vec3(0.5), b = vec3(0.5), c = vec3(1.0), d = vec3(0.0, 0.33, 0.67);
    return a + b * cos(6.28318 * (c * t + d));
}

void main()
{
    vec2 res = max(uResolution, vec2(1.0));
    vec2 uv = gl_FragCoord.xy / res;
    vec2 p = (2.0 * gl_FragCoord.xy - res) / min(res.x, res.y);
    float t = mod(uTime, 6.28318);
    float v = sin(p.x * 3.0 + t);
    v += sin((p.y * 3.0 + t) * 0.5);
    v += sin((p.x * 2.0 + p.y * 2.0 + t) * 0.5);
    v += sin(length(p * 2.5) + t);
    vec3 col = palette(v * 0.125 + 0.5);
    float vig = smoothstep(1.2, 0.3, length(uv - 0.5) * 1.5);
    gl_FragColor = vec4(col * (0.4 + 0.6 * vig), 1.0);
}
