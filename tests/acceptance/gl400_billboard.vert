// exercises: #version 400 core camera-facing billboards: the camera right/up vectors read from the rows of the view matrix (view[0][0], view[1][0], view[2][0]), a per-quad centre, size from a uniform, corner offsets from the texture coordinates
#version 400 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aTexCoords;

uniform mat4 view;
uniform mat4 projection;
uniform float billboardSize;

out vec2 vUv;
out float vDepthFade;

void main()
{
    vec3 cameraRight = vec3(view[0][0], view[1][0], view[2][0]);
    vec3 cameraUp = vec3(view[0][1], view[1][1], view[2][1]);
    vec3 center = aPos * 0.5;
    vec2 corner = aTexCoords - 0.5;
    float size = 0.6 + billboardSize * 0.5;
    vec3 world = center + (cameraRight * corner.x + cameraUp * corner.y) * size;
    vUv = aTexCoords;
    vec4 viewPos = view * vec4(world, 1.0);
    vDepthFade = clamp(-viewPos.z * 0.25, 0.0, 1.0);
    gl_Position = projection * viewPos;
}
