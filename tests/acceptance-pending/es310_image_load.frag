#version 310 es
// exercises: ESSL 3.10 image load: layout(rgba8, binding = 0) readonly uniform highp image2D, imageLoad and imageSize, precision highp image2D
// pending: E0300 GLSL error: Invalid struct member type (image2D uniform)
precision mediump float;
precision highp image2D;

layout(rgba8, binding = 0) readonly uniform highp image2D u_image;

in vec2 v_uv;
out vec4 o_color;

void main() {
    ivec2 size = imageSize(u_image);
    vec4 c = imageLoad(u_image, ivec2(v_uv * vec2(size)));
    o_color = vec4(c.rgb, 1.0);
}
