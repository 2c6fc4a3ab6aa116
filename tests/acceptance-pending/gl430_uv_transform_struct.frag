// exercises: #version 430 core a local struct with a mat2 member (a UV transform: rotation matrix and offset) built from uniforms and applied to texture coordinates, a struct returned by a helper
// pending: E0300 a struct with a mat2 member, used only as a local: GLSL error: unsupported matrix of the form matCx2 (in this case mat2x2) in std140 block layout (gfx-rs/wgpu#4375)
#version 430 core
layout(binding = 0) uniform sampler2D baseMap;
uniform float angle;
uniform vec2 scroll;

in vec2 vUv;
out vec4 FragColor;

struct UvTransform {
    mat2 rotation;
    vec2 offset;
};

UvTransform makeTransform(float a, vec2 o)
{
    float c = cos(a), s = sin(a);
    return UvTransform(mat2(c, s, -s, c), o);
}

void main()
{
    UvTransform t = makeTransform(angle, scroll * 0.2);
    vec2 uv = t.rotation * (vUv - 0.5) + 0.5 + t.offset;
    FragColor = vec4(texture(baseMap, uv).rgb, 1.0);
}
