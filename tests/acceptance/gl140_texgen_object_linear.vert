// exercises: texture coordinate generation (GL_OBJECT_LINEAR / GL_EYE_LINEAR emulation) with uniform vec4 planes, uniform int mode
#version 140

uniform mat4 modelView;
uniform mat4 projection;
uniform vec4 planeS;
uniform vec4 planeT;
uniform int texGenMode; // 0 = object linear, 1 = eye linear

in vec4 vertex;

out vec2 genCoord;

void main()
{
    vec4 eye = modelView * vertex;
    if (texGenMode == 0)
        genCoord = vec2(dot(planeS, vertex), dot(planeT, vertex));
    else
        genCoord = vec2(dot(planeS, eye), dot(planeT, eye));
    gl_Position = projection * eye;
}
