// exercises: ES 1.00 precision everywhere it may appear: default precision statements for float and int, lowp/mediump/highp on globals, locals, uniforms, varyings, struct members, function parameters and return types, const with precision, GL_FRAGMENT_PRECISION_HIGH guard for highp in a fragment shader
// pending: E0300 GLSL error: Expected Void, Struct or a type, found PrecisionQualifier(Low) (precision qualifiers on struct members and on function parameters are refused)
#version 100
precision mediump float;
precision mediump int;

struct Surface {
    lowp vec3 albedo;
    mediump float gloss;
    highp vec3 normal;
};

uniform lowp sampler2D u_tex;
uniform mediump vec3 u_lightDir;
uniform lowp vec4 u_tint;
uniform highp float u_scale;

varying mediump vec2 v_uv;
varying highp vec3 v_normal;

const lowp float kAmbient = 0.25;

highp float highAccuracyLength(highp vec3 v)
{
    return sqrt(dot(v, v));
}

lowp vec3 shade(in Surface s, mediump vec3 l, const lowp float ambient)
{
    mediump float nl = max(dot(s.normal, l), 0.0);
    lowp vec3 c = s.albedo * (ambient + (1.0 - ambient) * nl);
    return c + vec3(pow(nl, 8.0 + 32.0 * s.gloss) * 0.3);
}

void main()
{
    Surface s;
#ifdef GL_FRAGMENT_PRECISION_HIGH
    highp vec3 n = v_normal + vec3(v_uv - 0.5, 0.0) * u_scale;
#else
    mediump vec3 n = v_normal + vec3(v_uv - 0.5, 0.0) * u_scale;
#endif
    s.normal = n / highAccuracyLength(n + vec3(0.0, 0.0, 1e-3));
    s.albedo = texture2D(u_tex, v_uv).rgb * u_tint.rgb;
    s.gloss = v_uv.x;
    mediump int steps = 3;
    lowp vec3 c = shade(s, normalize(u_lightDir + vec3(0.0, 0.0, 0.5)), kAmbient);
    c = floor(c * float(steps) + 0.5) / float(steps) * 0.3 + c * 0.7;
    gl_FragColor = vec4(c, 1.0);
}
