#version 150
in vec3 position;
in vec3 normal;
uniform mat4 modelToWorld;
uniform mat4 worldToView;
uniform mat4 viewToClip;
out vec2 uv;
void main()
{
    float v = asin(position.z / length(position)) / 3.14159265 + 0.5;
    uv = vec2(normal.x, v);
    gl_Position = viewToClip * worldToView * modelToWorld * vec4(position, 1.0);
}
