// exercises: #version 410 core an array varying (out vec3 vLightDirs[2]) and a float array varying written in a constant loop, layout(location) on the arrays, a matching fragment stage
#version 410 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUv;

uniform vec3 lightPos;

layout(location = 0) out vec2 vUv;
layout(location = 1) out vec3 vLightDirs[2];
layout(location = 3) out float vFalloff[2];

void main()
{
    const vec3 offsets[2] = vec3[2](vec3(0.0, 0.0, 1.0), vec3(1.0, -1.0, 1.5));
    for (int i = 0; i < 2; ++i) {
        vec3 d = lightPos * 0.3 + offsets[i] - aPos;
        vLightDirs[i] = d;
        vFalloff[i] = 1.0 / (1.0 + dot(d, d) * 0.2);
    }
    vUv = aUv;
    gl_Position = vec4(aPos, 1.0);
}
