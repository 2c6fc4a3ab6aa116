// exercises: ES 1.00 precision qualifiers where effectc takes them: default precision statements for float and int, lowp/mediump/highp on uniforms, varyings, globals, locals, const and function return types, GL_FRAGMENT_PRECISION_HIGH guard in the global scope
#version 100
precision mediump float;
precision mediump int;

uniform lowp sampler2D u_tex;
uniform mediump vec3 u_lightDir;
uniform lowp vec4 u_tint;
uniform highp float u_scale;

varying mediump vec2 v_uv;
varying highp vec3 v_normal;

const lowp float kAmbient = 0.25;
#ifdef GL_FRAGMENT_PRECISION_HIGH
highp float g_gloss = 24.0;
#else
mediump float g_gloss = 24.0;
#endif

highp float highAccuracyLength(vec3 v)
{
    return sqrt(dot(v, v));
}

lowp vec3 shade(vec3 albedo, vec3 n, vec3 l)
{
    mediump float nl = max(dot(n, l), 0.0);
    lowp vec3 c = albedo * (kAmbient + (1.0 - kAmbient) * nl);
    return c + vec3(pow(nl, g_gloss) * 0.3);
}

void main()
{
    highp vec3 n = v_normal + vec3(v_uv - 0.5, 0.0) * u_scale;
    n /= highAccuracyLength(n + vec3(0.0, 0.0, 1e-3));
    lowp vec3 albedo = texture2D(u_tex, v_uv).rgb * u_tint.rgb;
    mediump int steps = 3;
    lowp vec3 c = shade(albedo, n, normalize(u_lightDir + vec3(0.0, 0.0, 0.5)));
    c = c * 0.7 + 0.3 * vec3(float(steps) / 4.0) * v_uv.x;
    gl_FragColor = vec4(c, 1.0);
}
