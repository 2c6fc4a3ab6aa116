// exercises: no #version line, animated water ripples: sin/cos of small arguments driven by a time uniform (kept in range with mod), a distorted texture2D lookup, highlights from the ripple slope, GL_ES precision guard
#ifdef GL_ES
precision mediump float;
#endif

uniform sampler2D u_water;
uniform float u_time;

varying vec2 v_uv;

void main()
{
    float t = mod(u_time, 6.2831853);
    vec2 p = v_uv - vec2(0.5, 0.45);
    float r = length(p);
    float wave = sin(r * 18.0 - t * 2.0) * 0.5 + 0.5;
    float slope = cos(r * 18.0 - t * 2.0);
    vec2 distort = p * (wave - 0.5) * 0.04 / (r + 0.2);
    vec3 c = texture2D(u_water, v_uv + distort).rgb;
    c = mix(c, vec3(0.1, 0.35, 0.55), 0.35);
    c += vec3(0.15) * smoothstep(0.6, 1.0, slope) * (1.0 - r);
    gl_FragColor = vec4(c, 1.0);
}
