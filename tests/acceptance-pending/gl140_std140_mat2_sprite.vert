// exercises: GLSL 1.40 std140 uniform block without an instance name holding a mat2 (columns padded to 16 bytes under std140) and a mat3 (three padded columns) before a vec2, a 2D sprite transform
// pending: E0300 GLSL error: unsupported matrix of the form matCx2 (mat2x2) in std140 block layout (gfx-rs/wgpu#4375)
#version 140

layout(std140) uniform Sprite {
    mat2 rotationScale;
    mat3 uvTransform;
    vec2 translation;
};

in vec2 position;
in vec2 texcoord;

out vec2 uv;

void main()
{
    uv = (uvTransform * vec3(texcoord, 1.0)).xy;
    vec2 p = rotationScale * position * 0.8 + translation * 0.2;
    gl_Position = vec4(p, 0.0, 1.0);
}
