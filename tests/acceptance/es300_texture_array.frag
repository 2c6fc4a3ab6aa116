#version 300 es
// exercises: ESSL 3.00 mediump sampler2DArray texture atlas for a voxel world: layer from a flat int face id, texture(sampler2DArray, vec3), precision statement for sampler2DArray
precision mediump float;
precision mediump sampler2DArray;

uniform sampler2DArray u_blocks;
uniform vec3 u_sunDir;

in vec2 v_uv;
in vec3 v_normal;
flat in int v_layer;

out vec4 o_color;

void main() {
    vec4 c = texture(u_blocks, vec3(v_uv, float(v_layer)));
    if (c.a < 0.1)
        discard;
    float light = 0.4 + 0.6 * max(dot(normalize(v_normal), normalize(u_sunDir)), 0.0);
    o_color = vec4(c.rgb * light, c.a);
}
