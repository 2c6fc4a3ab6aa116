#version 300 es
// exercises: ESSL 3.00 precision statements for the types without a default: precision lowp sampler2D, mediump samplerCube, highp int; precision qualifiers on uint, ivec, uniforms, inputs, the output, locals and a function return type
precision lowp sampler2D;
precision mediump samplerCube;
precision mediump float;
precision highp int;

uniform sampler2D u_albedo;
uniform samplerCube u_env;
uniform highp uint u_frame;
uniform mediump float u_mix;

in mediump vec2 v_uv;
in highp vec3 v_normal;

out lowp vec4 o_color;

mediump vec3 envLookup(vec3 dir, float amount) {
    return textureLod(u_env, dir, 0.0).rgb * amount;
}

void main() {
    highp ivec2 cell = ivec2(v_uv * 8.0);
    mediump uint parity = uint(cell.x + cell.y) & 1u;
    lowp vec3 base = texture(u_albedo, v_uv).rgb;
    lowp float k = 0.5 + 0.25 * float(parity) + 0.0 * float(u_frame);
    base *= k + 0.25;
    mediump vec3 env = envLookup(v_normal + vec3(v_uv - 0.5, 0.0), u_mix);
    o_color = vec4(mix(base, env, 0.4), 1.0);
}
