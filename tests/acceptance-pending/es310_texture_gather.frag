#version 310 es
// exercises: ESSL 3.10 textureGather (default red and explicit component 1 and 2), textureGatherOffset, textureGather on sampler2DShadow with a reference depth (4 comparisons), manual bilinear weights from the gathered quad, percentage-closer filtering
// pending: E0300 GLSL error: Unknown function 'textureGather'
precision highp float;
precision highp sampler2DShadow;

uniform sampler2D u_image;
uniform sampler2DShadow u_shadow;

in vec2 v_uv;
out vec4 o_color;

void main() {
    vec2 size = vec2(textureSize(u_image, 0));
    vec2 f = fract(v_uv * size - 0.5);
    vec4 r = textureGather(u_image, v_uv);
    vec4 g = textureGather(u_image, v_uv, 1);
    vec4 b = textureGatherOffset(u_image, v_uv, ivec2(1, -1), 2);
    // gather order: (i0,j1) (i1,j1) (i1,j0) (i0,j0)
    vec2 top = mix(vec2(r.w, g.w), vec2(r.z, g.z), f.x);
    vec2 bot = mix(vec2(r.x, g.x), vec2(r.y, g.y), f.x);
    vec2 rg = mix(top, bot, f.y);
    vec4 cmp = textureGather(u_shadow, v_uv, 0.5);
    float pcf = dot(cmp, vec4(0.25));
    vec3 c = vec3(rg, dot(b, vec4(0.25)));
    o_color = vec4(c * (0.4 + 0.6 * pcf), 1.0);
}
