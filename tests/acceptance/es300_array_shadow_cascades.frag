#version 300 es
// exercises: ESSL 3.00 sampler2DArrayShadow texture(sampler, vec4(uv, layer, ref)) for two shadow cascades chosen by view depth without branching, sampler2DShadow textureLod and textureOffset and textureProjOffset compare lookups, precision statements for both shadow sampler types
precision mediump float;
precision highp sampler2DArrayShadow;
precision highp sampler2DShadow;

uniform sampler2DArrayShadow u_cascades;
uniform sampler2DShadow u_spotShadow;
uniform float u_splitDepth;

in vec4 v_lightCoord;
in float v_viewDepth;
in vec2 v_uv;
out vec4 o_color;

void main() {
    vec3 sc = v_lightCoord.xyz / v_lightCoord.w * 0.5 + 0.5;
    float near = texture(u_cascades, vec4(sc.xy, 0.0, sc.z - 0.005));
    float far = texture(u_cascades, vec4(sc.xy * 0.5 + 0.25, 1.0, sc.z - 0.005));
    float blend = smoothstep(u_splitDepth - 0.1, u_splitDepth + 0.1, abs(v_viewDepth) * 0.25 + v_uv.x);
    float cascade = mix(near, far, blend);
    float spot = textureLod(u_spotShadow, vec3(v_uv, 0.5), 0.0);
    spot += textureOffset(u_spotShadow, vec3(v_uv, 0.5), ivec2(1, 0));
    spot += textureProjOffset(u_spotShadow, vec4(v_uv, 0.5, 1.0), ivec2(0, 1));
    spot /= 3.0;
    vec3 c = vec3(0.3, 0.35, 0.4) + vec3(0.7, 0.6, 0.5) * cascade * (0.5 + 0.5 * spot);
    o_color = vec4(c * (0.7 + 0.3 * v_uv.y), 1.0);
}
