// exercises: ES 1.00 #extension GL_EXT_shadow_samplers: sampler2DShadow, shadow2DEXT and shadow2DProjEXT compare lookups, 4-tap PCF, precision lowp sampler2DShadow
// pending: E0010 GLSL syntax error: extension not supported: GL_EXT_shadow_samplers
#version 100
#extension GL_EXT_shadow_samplers : require
precision mediump float;
precision lowp sampler2DShadow;

uniform sampler2DShadow u_shadowMap;
uniform sampler2D u_albedo;
uniform vec2 u_texel;

varying vec2 v_uv;
varying vec4 v_shadowCoord;

void main()
{
    vec3 sc = v_shadowCoord.xyz / v_shadowCoord.w;
    float lit = 0.0;
    lit += shadow2DEXT(u_shadowMap, sc + vec3(-u_texel.x, -u_texel.y, 0.0) * 0.01);
    lit += shadow2DEXT(u_shadowMap, sc + vec3( u_texel.x, -u_texel.y, 0.0) * 0.01);
    lit += shadow2DEXT(u_shadowMap, sc + vec3(-u_texel.x,  u_texel.y, 0.0) * 0.01);
    lit += shadow2DProjEXT(u_shadowMap, v_shadowCoord);
    lit *= 0.25;
    vec3 c = texture2D(u_albedo, v_uv).rgb;
    gl_FragColor = vec4(c * (0.3 + 0.7 * lit), 1.0);
}
