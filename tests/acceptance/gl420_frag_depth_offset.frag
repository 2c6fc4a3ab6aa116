// exercises: #version 420 core writing the built-in gl_FragDepth (no redeclaration) from gl_FragCoord.z plus a height-map offset, clamped to [0, 1], layout(binding) sampler, a height read shown as colour
#version 420 core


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
