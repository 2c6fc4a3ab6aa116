#version 300 es
// exercises: ESSL 3.00 shadow mapping with a highp sampler2DShadow (comparison sampler): textureProj and texture(vec3) compare lookups, 4-tap PCF with a constant loop, Lambert term
precision mediump float;
precision highp sampler2DShadow;

uniform sampler2D u_albedo;
uniform sampler2DShadow u_shadowMap;
uniform vec2 u_shadowTexel;

in vec2 v_uv;
in vec3 v_normal;
in vec3 v_lightDir;
in highp vec4 v_shadowCoord;

out vec4 o_color;

const vec2 offsets[4] = vec2[4](vec2(-0.5, -0.5), vec2(0.5, -0.5), vec2(-0.5, 0.5), vec2(0.5, 0.5));

void main() {
    highp vec3 sc = v_shadowCoord.xyz / v_shadowCoord.w;
    float lit = textureProj(u_shadowMap, v_shadowCoord) * 0.2;
    for (int i = 0; i < 4; i++)
        lit += 0.2 * texture(u_shadowMap, vec3(sc.xy + offsets[i] * u_shadowTexel, sc.z));
    float ndotl = max(dot(normalize(v_normal), normalize(v_lightDir)), 0.0);
    vec3 c = texture(u_albedo, v_uv).rgb;
    o_color = vec4(c * (0.25 + 0.75 * lit * ndotl), 1.0);
}
