// exercises: GLSL 4.30 image load (imageSize is 4.30): a readonly image2D uniform with a format qualifier (rgba8) and binding, imageLoad at an integer coordinate, imageSize
// pending: E0206 `image2D` is not supported: effects sample sampler2D and samplerCube
#version 430 core

layout(binding = 0, rgba8) readonly uniform image2D img;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 fragColor;

void main()
{
    ivec2 size = imageSize(img);
    vec4 c = imageLoad(img, ivec2(uv * vec2(size)));
    fragColor = vec4(c.rgb * 0.8 + vec3(uv, 0.0) * 0.2, 1.0);
}
