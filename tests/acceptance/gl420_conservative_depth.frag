// exercises: #version 420 core gl_FragDepth redeclared with layout(depth_greater), writing gl_FragDepth from gl_FragCoord.z plus a height offset, a parallax-style height read
#version 420 core
layout(depth_greater) out float gl_FragDepth;

layout(binding = 0) uniform sampler2D heightMap;
uniform float depthScale;

in vec2 TexCoords;
out vec4 FragColor;

void main()
{
    float h = texture(heightMap, TexCoords).r;
    gl_FragDepth = clamp(gl_FragCoord.z + (1.0 - h) * depthScale * 0.01, 0.0, 1.0);
    FragColor = vec4(vec3(h) * 0.6 + vec3(TexCoords, 0.5) * 0.4, 1.0);
}
