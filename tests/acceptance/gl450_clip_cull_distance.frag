// exercises: #version 450 core the fragment stage of a clipped draw: the uv input of a vertex stage that writes gl_ClipDistance/gl_CullDistance, a checker from smoothstep so the clipped edge shows against the pattern
#version 450 core
uniform sampler2D baseMap;
in vec2 vUv;
out vec4 FragColor;

void main()
{
    vec2 s = smoothstep(0.45, 0.55, fract(vUv * 4.0));
    float checker = abs(s.x - s.y);
    FragColor = vec4(texture(baseMap, vUv).rgb * (0.6 + 0.4 * checker), 1.0);
}
