// exercises: GLSL 1.50 output interface block without an instance name (members in the global scope: `out VertexData { vec3 color; vec2 uv; };`), gl_Position built in
#version 150

uniform mat4 modelViewProjection;

in vec3 position;
in vec4 color;
in vec2 texcoord;

out VertexData {
    vec3 vertColor;
    vec2 vertUV;
};

void main()
{
    vertColor = color.rgb * 0.8 + 0.1;
    vertUV = texcoord;
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
