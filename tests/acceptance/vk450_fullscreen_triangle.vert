// exercises: Vulkan GLSL 4.50 full-screen triangle from gl_VertexIndex (no vertex buffer), layout(location = 0) out, Vulkan's top-left UV origin
#version 450
layout(location = 0) out vec2 outUV;

void main() {
    outUV = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    gl_Position = vec4(outUV * 2.0 - 1.0, 0.0, 1.0);
}
