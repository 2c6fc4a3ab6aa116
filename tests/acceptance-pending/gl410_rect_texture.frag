// exercises: #version 410 core sampler2DRect addressed in texels (texture(sampler2DRect, vec2)), textureSize on a rectangle texture, a video-frame style lookup with unnormalised coordinates
// pending: E0206 `sampler2DRect` is not supported: effects sample sampler2D and samplerCube
#version 410 core
uniform sampler2DRect videoFrame;
in vec2 vUv;
out vec4 FragColor;

void main()
{
    vec2 size = vec2(textureSize(videoFrame));
    vec3 c = texture(videoFrame, vUv * size).rgb;
    FragColor = vec4(c, 1.0);
}
