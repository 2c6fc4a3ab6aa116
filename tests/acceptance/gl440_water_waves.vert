// exercises: #version 440 core Gerstner water waves in the vertex stage: a const array of wave structs, sin/cos of bounded phases, an analytic normal from the wave sum, time, layout(location) in/out, an explicit uniform block-free loop
#version 440 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUv;

uniform mat4 projection;
uniform mat4 view;
uniform float time;

layout(location = 0) out vec3 vNormal;
layout(location = 1) out vec2 vUv;
layout(location = 2) out float vCrest;

struct Wave {
    vec2 dir;
    float amplitude;
    float wavelength;
};

const Wave waves[3] = Wave[3](
    Wave(vec2(1.0, 0.0), 0.05, 0.8),
    Wave(vec2(0.6, 0.8), 0.03, 0.5),
    Wave(vec2(-0.3, 0.95), 0.02, 0.35));

void main()
{
    vec3 p = aPos;
    vec3 n = vec3(0.0, 0.0, 1.0);
    float t = fract(time * 0.1) * 6.2831853;
    for (int i = 0; i < waves.length(); ++i) {
        float k = 6.2831853 / waves[i].wavelength;
        float phase = k * dot(waves[i].dir, aPos.xy) + t;
        p.xy += waves[i].dir * waves[i].amplitude * 0.5 * cos(phase);
        p.z += waves[i].amplitude * sin(phase);
        n.xy -= waves[i].dir * k * waves[i].amplitude * cos(phase);
    }
    vNormal = normalize(n);
    vUv = aUv;
    vCrest = p.z * 5.0 + 0.5;
    gl_Position = projection * view * vec4(p, 1.0);
}
