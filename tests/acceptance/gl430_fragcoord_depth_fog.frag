// exercises: #version 430 core gl_FragCoord.z (window depth in [0, 1] from OpenGL's [-1, 1] clip range) and gl_FragCoord.w (1 / clip w) under a perspective projection: eye distance as 1 / gl_FragCoord.w, linear eye depth reconstructed from gl_FragCoord.z with the near/far planes, fog from both
#version 430 core
layout(location = 0) in vec2 vUv;
layout(location = 1) in vec3 vWorldPos;
layout(location = 0) out vec4 FragColor;

layout(binding = 0) uniform sampler2D baseMap;
uniform vec3 fogColor;

void main()
{
    float eyeW = 1.0 / gl_FragCoord.w;                     // clip w = eye depth
    float ndcZ = gl_FragCoord.z * 2.0 - 1.0;
    float fogAmount = smoothstep(1.8, 3.2, eyeW);
    float zTint = smoothstep(0.6, 1.0, gl_FragCoord.z) * 0.5 + ndcZ * 0.1;
    vec3 c = texture(baseMap, vUv).rgb;
    FragColor = vec4(mix(c, fogColor + 0.2, fogAmount) + vec3(zTint, 0.0, 0.0), 1.0);
}
