#version 300 es
// exercises: ESSL 3.00 ?: selecting whole structs and arrays (cond ? lightA : lightB, cond ? arrA : arrB), uniform mat3 array u_palette[2], nested ternaries, ternary as an lvalue-free argument, struct member access on a ternary result
precision highp float;

struct Light { vec3 color; float intensity; };

uniform mat3 u_palette[2];
uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

void main() {
    Light warm = Light(vec3(1.0, 0.7, 0.4), 0.9);
    Light cool = Light(vec3(0.4, 0.6, 1.0), 0.7);
    float ramp = smoothstep(0.3, 0.7, v_uv.x);
    bool left = ramp < 0.5;
    Light l = left ? warm : cool;
    float arrA[2] = float[2](0.2, 0.4);
    float arrB[2] = float[2](0.6, 0.8);
    float pick[2] = v_uv.y > 0.5 ? arrA : arrB;
    float level = v_uv.y < 0.25 ? 0.2 : v_uv.y < 0.75 ? 0.5 : 0.8;
    mat3 pal = u_palette[left ? 0 : 1];
    vec3 tex = texture(u_tex, v_uv).rgb;
    vec3 c = (pal * tex) * 0.4 + l.color * l.intensity * 0.4;
    c += vec3(pick[0], pick[1], level) * 0.2;
    c *= (left ? warm : cool).intensity;
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
