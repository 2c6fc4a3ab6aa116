// exercises: no #version line, ES 1.00 precision qualifiers behind GL_ES macros (lowp/mediump/highp on varyings, uniforms, locals, function parameters and returns; a default precision statement for float and int), the usual LOWP/MEDIUMP/HIGHP #define idiom that keeps desktop GLSL 1.10 happy
#ifdef GL_ES
precision mediump float;
precision mediump int;
#define LOWP lowp
#define MEDIUMP mediump
#define HIGHP highp
#else
#define LOWP
#define MEDIUMP
#define HIGHP
#endif

uniform LOWP vec4 u_tint;
uniform MEDIUMP float u_gain;
uniform sampler2D u_texture;

varying MEDIUMP vec2 v_texCoord;
varying LOWP vec4 v_color;

LOWP vec3 tonemap(MEDIUMP vec3 c)
{
    HIGHP vec3 x = c * u_gain * 2.0;
    return x / (1.0 + x);
}

void main()
{
    LOWP vec4 tex = texture2D(u_texture, v_texCoord);
    MEDIUMP int level = 2;
    HIGHP float weight = float(level) * 0.25;
    LOWP vec3 c = mix(tex.rgb, v_color.rgb * u_tint.rgb, weight);
    gl_FragColor = vec4(tonemap(c), tex.a);
}
