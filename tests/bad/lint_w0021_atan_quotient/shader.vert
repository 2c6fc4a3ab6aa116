#version 150
in vec3 position;
in vec3 normal;
uniform mat4 modelToWorld;
uniform mat4 worldToView;
uniform mat4 viewToClip;
out vec2 uv;
void main()
{
    float v = atan(position.y / position.x) / 6.2831853 + 0.5;
    uv = vec2(normal.x, v);
    gl_Position = viewToClip * worldToView * modelToWorld * vec4(position, 1.0);
}
