// exercises: GLSL 1.30 camera-facing billboard: right and up vectors read from the rows of the view matrix (view[0][0], view[1][0], ...), a per-vertex corner from the texture coordinate, size from a uniform, model centre from a uniform vec3
#version 130

uniform mat4 view;
uniform mat4 projection;
uniform vec3 centre;
uniform float size;

in vec3 position;
in vec2 texcoord;

out vec2 uv;
out float fade;

void main()
{
    vec3 right = vec3(view[0][0], view[1][0], view[2][0]);
    vec3 up = vec3(view[0][1], view[1][1], view[2][1]);
    vec2 corner = texcoord * 2.0 - 1.0;
    vec3 world = centre * 0.2 + (right * corner.x + up * corner.y) * (0.4 + size);
    uv = texcoord;
    fade = 1.0 - 0.5 * length(corner) + 0.1 * position.z;
    gl_Position = projection * view * vec4(world, 1.0);
}
