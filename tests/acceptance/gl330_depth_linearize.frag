// exercises: #version 330 core LearnOpenGL depth testing: gl_FragCoord.z back to NDC (z * 2 - 1) and to linear eye depth with near/far planes, visualised in grey and tinted by a texture
#version 330 core
uniform sampler2D texture1;
uniform float near;
uniform float far;

in vec2 TexCoords;
out vec4 FragColor;

float LinearizeDepth(float depth)
{
    float z = depth * 2.0 - 1.0;
    float n = 0.1 + near * 0.1;
    float f = 3.0 + far * 4.0;
    return (2.0 * n * f) / (f + n - z * (f - n));
}

void main()
{
    float depth = LinearizeDepth(gl_FragCoord.z) / 4.0;
    vec3 tex = texture(texture1, TexCoords).rgb;
    FragColor = vec4(mix(tex, vec3(depth), 0.5), 1.0);
}
