#version 300 es
// exercises: ESSL 3.00 sampler3D with precision mediump sampler3D: texture, textureLod and texelFetch on a volume, 8-step constant-bound ray march through a 3D noise texture, textureSize ivec3
// pending: E0206 `sampler3D` is not supported: effects sample sampler2D and samplerCube
precision mediump float;
precision mediump sampler3D;

uniform sampler3D u_volume;
uniform float u_density;

in vec2 v_uv;
out vec4 o_color;

void main() {
    vec3 pos = vec3(v_uv, 0.0);
    vec3 dir = vec3(0.0, 0.0, 1.0 / 8.0);
    float acc = 0.0;
    for (int i = 0; i < 8; i++) {
        acc += textureLod(u_volume, pos, 0.0).r * u_density * 0.25;
        pos += dir;
    }
    ivec3 size = textureSize(u_volume, 0);
    vec4 corner = texelFetch(u_volume, ivec3(0), 0);
    vec3 c = vec3(acc) + 0.1 * texture(u_volume, vec3(v_uv, 0.5)).rgb + 0.01 * float(size.x) * corner.rgb;
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
