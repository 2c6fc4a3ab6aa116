// exercises: GLSL 1.20 camera-facing billboard built in the vertex shader: camera right/up vectors taken from the view matrix's rows (transpose of its upper 3x3 via mat3(mat4)), a per-vertex corner offset, varying texture coordinate
#version 120

uniform mat4 view;
uniform mat4 projection;
uniform vec3 center;
uniform float size;

attribute vec3 position;
attribute vec2 texcoord;

varying vec2 uv;
varying float fade;

void main()
{
    mat3 rotation = mat3(view);                       // upper-left 3x3 (GLSL 1.20 constructor)
    mat3 cameraToWorld = transpose(rotation);
    vec3 right = cameraToWorld[0];
    vec3 up = cameraToWorld[1];
    vec2 corner = position.xy;                        // the quad's own offsets
    vec3 world = (center - 0.5) * 0.3 + (right * corner.x + up * corner.y) * (0.6 + 0.4 * size);
    uv = texcoord;
    fade = 0.5 + 0.5 * corner.y;
    gl_Position = projection * view * vec4(world, 1.0);
}
