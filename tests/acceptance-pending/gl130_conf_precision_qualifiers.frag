// exercises: GLSL 1.30 precision qualifiers on desktop (accepted, no effect on the result): highp/mediump/lowp on locals, uniforms, inputs, outputs and function parameters and returns, default precision statements for float and int, a precision statement inside a block scope
// pending: E0300 GLSL error: Expected RightParen, found PrecisionQualifier(Low) (precision qualifiers on function parameters); also a precision statement inside a function body is refused (Expected LeftParen ..., found Precision)
#version 130

precision highp float;
precision mediump int;

uniform lowp sampler2D tex;
uniform mediump float strength;
in highp vec2 uv;
out lowp vec4 fragColor;

mediump vec3 tone(lowp vec3 c, highp float k)
{
    precision lowp float;      // block-scoped default
    float x = k * 0.5;
    return c * (0.5 + x);
}

void main()
{
    highp vec3 t = texture(tex, uv).rgb;
    mediump int n = 3;
    lowp float w = 1.0 / float(n);
    highp vec3 c = tone(t, strength) * (1.0 - w) + vec3(uv, 0.5) * w;
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
