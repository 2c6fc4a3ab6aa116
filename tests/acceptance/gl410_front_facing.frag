// exercises: #version 410 core gl_FrontFacing choosing between two materials and flipping the normal (two-sided lighting), ternary on a bool built-in
#version 410 core
uniform sampler2D frontMap;
uniform sampler2D backMap;
uniform vec3 lightDir;

in vec3 Normal;
in vec2 TexCoords;
out vec4 FragColor;

void main()
{
    vec3 n = normalize(Normal - 0.5 + vec3(0.0, 0.0, 0.6));
    n = gl_FrontFacing ? n : -n;
    vec3 front = texture(frontMap, TexCoords).rgb;   // both sampled in uniform control flow
    vec3 back = texture(backMap, TexCoords).bgr;
    vec3 albedo = gl_FrontFacing ? front : back;
    vec3 l = normalize(lightDir + vec3(0.0, 0.0, 1.0));
    float diff = max(dot(n, l), 0.0);
    vec3 sideTint = gl_FrontFacing ? vec3(1.0, 0.9, 0.8) : vec3(0.3, 0.4, 1.0);
    FragColor = vec4(albedo * (0.25 + 0.75 * diff) * sideTint, 1.0);
}
