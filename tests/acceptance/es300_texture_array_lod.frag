#version 300 es
// exercises: ESSL 3.00 sampler2DArray lookups besides texture(): textureLod, textureOffset, textureGrad, texelFetch with an ivec3 (layer in z), textureSize returning ivec3 (layer count in z), layer cross-fade by a uniform, precision lowp sampler2DArray
precision mediump float;
precision lowp sampler2DArray;

uniform sampler2DArray u_layers;
uniform float u_fade;

in vec2 v_uv;
out vec4 o_color;

void main() {
    ivec3 size = textureSize(u_layers, 0);
    float last = float(size.z - 1);
    vec4 a = textureLod(u_layers, vec3(v_uv, 0.0), 0.0);
    vec4 b = textureOffset(u_layers, vec3(v_uv, last), ivec2(2, 2));
    vec4 g = textureGrad(u_layers, vec3(v_uv, 1.0), vec2(0.01, 0.0), vec2(0.0, 0.01));
    ivec3 texel = ivec3(clamp(ivec2(v_uv * vec2(size.xy)), ivec2(0), size.xy - 1), 1);
    vec4 f = texelFetch(u_layers, texel, 0);
    vec4 c = mix(a, b, u_fade);
    c = mix(c, 0.5 * (g + f), 0.3);
    o_color = vec4(c.rgb, 1.0);
}
