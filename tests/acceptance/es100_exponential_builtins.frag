// exercises: ES 1.00 exponential built-ins with scalar and vector overloads: pow (positive base), exp, log, exp2, log2, sqrt, inversesqrt, all on strictly positive arguments; gamma encode/decode of a texture
#version 100
precision mediump float;

uniform sampler2D u_image;
uniform float u_exposure;
uniform float u_gamma;

varying vec2 v_uv;

void main()
{
    vec3 srgb = texture2D(u_image, v_uv).rgb;
    vec3 linear = pow(srgb + 0.001, vec3(2.2));
    vec3 exposed = vec3(1.0) - exp(-linear * (1.0 + u_exposure * 2.0));
    float lum = dot(exposed, vec3(0.2126, 0.7152, 0.0722)) + 0.01;
    float ev = log2(lum) / 8.0 + 0.5;
    float nat = log(1.0 + v_uv.x * 1.718);     // 0..1
    float e2 = exp2(v_uv.y) - 1.0;             // 0..1
    vec2 r = sqrt(v_uv + 0.01);
    float inv = inversesqrt(1.0 + v_uv.x * 3.0); // 0.5..1
    vec3 outc = pow(exposed, vec3(1.0 / (1.5 + u_gamma)));
    outc = mix(outc, vec3(nat, e2, ev), 0.3);
    outc.rg *= vec2(r.x, inv);
    outc.b = mix(outc.b, r.y, 0.25);
    gl_FragColor = vec4(outc, 1.0);
}
