// exercises: #version 440 core layout(location = N, component = M) packing two vec2 outputs and a float into shared locations, layout(location) inputs
// pending: E0301 layout(location = N, component = M) outputs sharing a location: Entry point main at Vertex is invalid: Multiple bindings at location 0 are present
#version 440 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUv;
layout(location = 2) in vec3 aNormal;

layout(location = 0, component = 0) out vec2 vUv;
layout(location = 0, component = 2) out vec2 vUvDetail;
layout(location = 1, component = 0) out vec3 vNormal;
layout(location = 1, component = 3) out float vFade;

void main()
{
    vUv = aUv;
    vUvDetail = aUv * 4.0;
    vNormal = aNormal;
    vFade = aPos.x * 0.5 + 0.5;
    gl_Position = vec4(aPos, 1.0);
}
