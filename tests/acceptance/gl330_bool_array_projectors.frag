// exercises: GLSL 3.30 uniform bool array enabled[N] with N a const int, texture() of projector cookies inside a constant loop under that uniform condition (uniform control flow, no W0030), uniform mat4 array
#version 330 core
const int PROJECTORS = 3;

uniform bool enabled[PROJECTORS];
uniform mat4 projectorMatrix[PROJECTORS];
uniform sampler2D cookie;
uniform sampler2D albedo;

in vec3 vWorldPos;
in vec2 vUv;
out vec4 fragColor;

void main()
{
    vec3 light = vec3(0.15);
    for (int i = 0; i < PROJECTORS; i++) {
        if (enabled[i]) {
            vec4 p = projectorMatrix[i] * vec4(vWorldPos, 1.0);
            vec2 uv = p.xy / p.w * 0.5 + 0.5;
            float inside = step(0.0, p.w) * step(0.0, uv.x) * step(uv.x, 1.0) * step(0.0, uv.y) * step(uv.y, 1.0);
            light += texture(cookie, uv).rgb * inside;
        }
    }
    fragColor = vec4(texture(albedo, vUv).rgb * light, 1.0);
}
