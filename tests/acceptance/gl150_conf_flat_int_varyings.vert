// exercises: GLSL 1.50 flat integer outputs: flat out int, flat out ivec2 and flat out uint computed from the vertex's texture coordinate cell, a smooth vec2 alongside, paired with its fragment shader
#version 150

uniform mat4 modelViewProjection;
in vec3 position;
in vec2 texcoord;

flat out int cell;
flat out ivec2 cellXY;
flat out uint parity;
out vec2 uv;

void main()
{
    ivec2 c = ivec2(texcoord * 3.99);
    cellXY = c;
    cell = c.x + c.y * 4;
    parity = uint(c.x + c.y) & 1u;
    uv = texcoord;
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
