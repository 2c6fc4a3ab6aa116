#version 300 es
// exercises: ESSL 3.00 textureSize on every shadow and array sampler (sampler2DShadow -> ivec2, samplerCubeShadow -> ivec2, sampler2DArrayShadow -> ivec3, sampler2DArray -> ivec3), textureGrad on samplerCubeShadow, texture on sampler2DArrayShadow with the layer from the size
precision mediump float;
precision highp sampler2DShadow;
precision highp samplerCubeShadow;
precision highp sampler2DArrayShadow;
precision mediump sampler2DArray;

uniform sampler2DShadow u_shadow2D;
uniform samplerCubeShadow u_shadowCube;
uniform sampler2DArrayShadow u_shadowArray;
uniform sampler2DArray u_layers;

in vec2 v_uv;
out vec4 o_color;

void main() {
    ivec2 s2 = textureSize(u_shadow2D, 0);
    ivec2 sc = textureSize(u_shadowCube, 0);
    ivec3 sa = textureSize(u_shadowArray, 0);
    ivec3 sl = textureSize(u_layers, 0);
    float lastLayer = float(sa.z - 1);
    float a = texture(u_shadowArray, vec4(v_uv, lastLayer, 0.5));
    vec3 dir = vec3(v_uv * 2.0 - 1.0, 1.0);
    float c = textureGrad(u_shadowCube, vec4(dir, 0.5), vec3(0.01, 0.0, 0.0), vec3(0.0, 0.01, 0.0));
    float s = texture(u_shadow2D, vec3(v_uv, 0.5));
    vec3 layer = texture(u_layers, vec3(v_uv, float(sl.z - 1))).rgb;
    vec3 sizes = vec3(float(s2.x) / 64.0, float(sc.y) / 64.0, float(sa.x + sl.y) / 128.0);
    o_color = vec4(clamp(layer * (0.4 + 0.2 * (a + c + s)) + 0.1 * sizes, 0.0, 1.0), 1.0);
}
