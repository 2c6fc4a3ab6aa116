// exercises: ES 1.00 post-processing chain on a full-screen quad: chromatic aberration with three offset texture2D taps, contrast/saturation with mix against luma, ordered dither from a 4x4 Bayer pattern built with mod/floor of gl_FragCoord (no sine hash), radial vignette with smoothstep
#version 100
precision highp float;

uniform sampler2D u_scene;
uniform float u_saturation;
uniform float u_contrast;
uniform float u_aberration;

varying vec2 v_uv;

float bayer2(vec2 a)
{
    a = floor(a);
    return fract(dot(a, vec2(0.5, a.y * 0.75)));
}

float bayer4(vec2 a)
{
    return bayer2(0.5 * a) * 0.25 + bayer2(a);
}

void main()
{
    vec2 d = (v_uv - 0.5) * u_aberration * 0.02;
    vec3 c;
    c.r = texture2D(u_scene, v_uv + d).r;
    c.g = texture2D(u_scene, v_uv).g;
    c.b = texture2D(u_scene, v_uv - d).b;
    float l = dot(c, vec3(0.2126, 0.7152, 0.0722));
    c = mix(vec3(l), c, 0.5 + u_saturation);
    c = (c - 0.5) * (0.75 + u_contrast * 0.5) + 0.5;
    float vig = smoothstep(0.85, 0.25, length(v_uv - 0.5));
    c *= 0.35 + 0.65 * vig;
    c += (bayer4(gl_FragCoord.xy) - 0.5) / 64.0;
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
