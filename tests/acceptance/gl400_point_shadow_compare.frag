// exercises: #version 400 core samplerCubeShadow point-light shadows with texture(samplerCubeShadow, vec4), 4 jittered taps from a const vec3 array, layout(location) output
#version 400 core
layout(location = 0) out vec4 FragColor;

in vec3 FragPos;
in vec3 Normal;

uniform samplerCubeShadow shadowCube;
uniform vec3 lightPos;
uniform float farPlane;

const vec3 jitter[4] = vec3[](vec3(1, 1, 1), vec3(-1, -1, 1), vec3(-1, 1, -1), vec3(1, -1, -1));

void main()
{
    vec3 toFrag = FragPos - lightPos;
    float depth = length(toFrag) / farPlane - 0.002;
    float lit = 0.0;
    for (int i = 0; i < 4; ++i)
        lit += texture(shadowCube, vec4(toFrag + jitter[i] * 0.01 * length(toFrag), depth));
    lit *= 0.25;
    float ndotl = max(dot(normalize(Normal), normalize(-toFrag)), 0.0);
    FragColor = vec4(vec3(0.05) + vec3(0.9) * ndotl * lit, 1.0);
}
