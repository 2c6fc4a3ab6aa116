#version 150
in vec3 modelPosition;
uniform sampler2D diffuseMap;
uniform float height;
out vec4 fragColor;
const float PI = 3.14159265358979;
void main()
{
    float u = atan(modelPosition.y, modelPosition.x) / (2.0 * PI) + 0.5;
    float v = modelPosition.z / height + 0.5;
    fragColor = vec4(texture(diffuseMap, vec2(u, v)).rgb, 1.0);
}
