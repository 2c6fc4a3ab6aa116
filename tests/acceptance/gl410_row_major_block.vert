// exercises: #version 410 core layout(std140, row_major) uniform block of mat4s (matrix layout qualifier on the block), a column_major override on one member, layout(shared) on a second block, vector * matrix order for a row-major upload
#version 410 core
layout(std140, row_major) uniform Transforms {
    mat4 world;
    layout(column_major) mat4 viewProj;
    vec4 tint;
};

layout(shared) uniform Material {
    vec4 baseColor;
    float wobble;
};

layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUv;

layout(location = 0) out vec4 vColor;
layout(location = 1) out vec2 vUv;

void main()
{
    vec4 p = world * vec4(aPos, 1.0);
    vColor = tint * 0.5 + baseColor * 0.5 + vec4(aUv * wobble, 0.0, 0.0) * 0.2;
    vUv = aUv;
    gl_Position = viewProj * p;
}
