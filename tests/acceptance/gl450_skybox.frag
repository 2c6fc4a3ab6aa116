// exercises: #version 450 core skybox fragment stage: samplerCube lookup with a direction varying, a horizon fog band from the direction's y, layout(location) in/out
#version 450 core
layout(location = 0) in vec3 vTexCoords;
layout(location = 0) out vec4 FragColor;

layout(binding = 0) uniform samplerCube skybox;
uniform vec3 fogColor;

void main()
{
    vec3 dir = normalize(vTexCoords - vec3(0.5, 0.5, 0.0) + vec3(0.0, 0.0, -0.7));
    vec3 sky = texture(skybox, dir).rgb;
    float horizon = 1.0 - smoothstep(0.0, 0.4, abs(dir.y));
    FragColor = vec4(mix(sky, fogColor, horizon * 0.5), 1.0);
}
