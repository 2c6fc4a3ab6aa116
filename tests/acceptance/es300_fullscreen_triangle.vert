#version 300 es
// exercises: ES 3.00 attribute-less full-screen triangle, gl_VertexID, const vec2 array indexed by int

out vec2 uv;

const vec2 positions[3] = vec2[3](vec2(-1.0, -1.0), vec2(3.0, -1.0), vec2(-1.0, 3.0));

void main()
{
    vec2 p = positions[gl_VertexID];
    uv = p * 0.5 + 0.5;
    gl_Position = vec4(p, 0.0, 1.0);
}
