// exercises: GLSL 1.50 input interface block without an instance name matching the vertex stage's, vertex colour modulating a texture
#version 150

uniform sampler2D tex;

in VertexData {
    vec3 vertColor;
    vec2 vertUV;
};

out vec4 outColor;

void main()
{
    outColor = vec4(texture(tex, vertUV).rgb * vertColor, 1.0);
}
