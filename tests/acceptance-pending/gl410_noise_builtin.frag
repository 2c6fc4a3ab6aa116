// exercises: #version 410 core the noise1/noise2/noise3/noise4 built-ins (deprecated in 4.40; most drivers return 0), mixed in with a weight so the picture stays the texture
// pending: E0300 GLSL error: Unknown function 'noise1' (noise2, noise3, noise4 too)
#version 410 core
uniform sampler2D baseMap;
in vec2 vUv;
out vec4 FragColor;

void main()
{
    float n1 = noise1(vUv.x * 4.0);
    vec2 n2 = noise2(vUv * 4.0);
    vec3 n3 = noise3(vec3(vUv, 0.5));
    vec4 n4 = noise4(vec4(vUv, 0.5, 0.25));
    vec3 c = texture(baseMap, vUv).rgb;
    FragColor = vec4(c + (vec3(n1) + vec3(n2, 0.0) + n3 + n4.xyz) * 0.0625, 1.0);
}
