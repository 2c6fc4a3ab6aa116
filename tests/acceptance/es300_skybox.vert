#version 300 es
// exercises: ES 3.00 skybox via inverse(mat3(view)) to rotate clip-space directions to world (full-screen quad trick)

layout(location = 0) in vec2 aPosition; // NDC quad

uniform mat4 projection;
uniform mat4 view;

out vec3 vDirection;

void main()
{
    mat3 viewToWorld = inverse(mat3(view));
    vec4 unprojected = inverse(projection) * vec4(aPosition, 1.0, 1.0);
    vDirection = viewToWorld * unprojected.xyz;
    gl_Position = vec4(aPosition, 1.0, 1.0);
}
