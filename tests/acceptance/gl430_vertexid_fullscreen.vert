// exercises: #version 430 core an attribute-less full-screen triangle whose corners come arithmetically from gl_VertexID (<<, &, int to float), uv for a post-processing pass, layout(location = 0) out
#version 430 core
layout(location = 0) out vec2 vUv;

void main()
{
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    vUv = corner;
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
