// exercises: GLSL 1.30 precision qualifiers (no effect on desktop, but legal): default precision statements for float and int, highp/mediump/lowp on locals, uniforms, varyings, function parameters and return types, invariant-free lowp colour math
// pending: E0300 GLSL error: Expected RightParen, found PrecisionQualifier(Medium) (precision qualifier on a function return type / parameter)
#version 130

precision highp float;
precision mediump int;

uniform lowp vec4 tint;
uniform mediump float strength;
uniform sampler2D image;

in highp vec2 uv;
in mediump vec3 normal;
out lowp vec4 fragColor;

mediump float halfLambert(mediump vec3 n, highp vec3 l)
{
    return dot(n, l) * 0.5 + 0.5;
}

void main()
{
    highp vec3 l = normalize(vec3(0.3, 0.5, 0.8));
    mediump vec3 n = normalize(normal - 0.5 + vec3(0.0, 0.0, 1.0));
    lowp vec3 base = texture(image, uv).rgb;
    mediump int bands = 4;
    lowp float shade = floor(halfLambert(n, l) * float(bands) + 0.3) / float(bands);
    fragColor = vec4(mix(base * shade, tint.rgb, strength * 0.3), 1.0);
}
