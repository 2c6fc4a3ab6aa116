// exercises: ES 1.00 `sample`, `patch`, `buffer` and `precise` as identifiers (reserved only in later GLSL), a helper named sample, 5-tap blur with texture2D
#version 100
precision mediump float;

uniform sampler2D buffer;
uniform vec2 u_texel;

varying vec2 v_uv;

vec4 sample(vec2 offset)
{
    return texture2D(buffer, v_uv + offset * u_texel);
}

void main()
{
    vec4 patch = sample(vec2(0.0)) * 0.4;
    float precise = 0.15;
    patch += precise * (sample(vec2(1.0, 0.0)) + sample(vec2(-1.0, 0.0))
                      + sample(vec2(0.0, 1.0)) + sample(vec2(0.0, -1.0)));
    gl_FragColor = patch;
}
