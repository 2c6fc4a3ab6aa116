// exercises: GLSL 1.10 alpha-tested foliage: texture2D before a discard on a computed alpha (the lookup stays in uniform control flow), smoothstep cut-out mask, gl_FragColor after discard
#version 110

uniform sampler2D leaves;
uniform float cutoff;

varying vec2 uv;
varying vec3 shade;

void main()
{
    vec4 texel = texture2D(leaves, uv);
    vec2 d = uv - vec2(0.5);
    float mask = (1.0 - smoothstep(0.2, 0.45, length(d))) * (0.5 + 0.5 * texel.g);
    if (mask < cutoff * 0.5)
        discard;
    gl_FragColor = vec4(texel.rgb * shade, 1.0);
}
