// exercises: #version 440 core HDR post-process: exposure, a switch on a uniform int choosing Reinhard, ACES filmic (Narkowicz fit) or Uncharted 2 tone mapping functions, gamma correction with pow(vec3, vec3), layout(binding) sampler, layout(location) in/out
#version 440 core
layout(binding = 0) uniform sampler2D hdrBuffer;
uniform float exposure;
uniform int toneMapper;

layout(location = 0) in vec2 TexCoords;
layout(location = 0) out vec4 FragColor;

vec3 reinhard(vec3 x) { return x / (1.0 + x); }

vec3 acesFilm(vec3 x)
{
    const float a = 2.51, b = 0.03, c = 2.43, d = 0.59, e = 0.14;
    return clamp((x * (a * x + b)) / (x * (c * x + d) + e), 0.0, 1.0);
}

vec3 uncharted2(vec3 x)
{
    const float A = 0.15, B = 0.50, C = 0.10, D = 0.20, E = 0.02, F = 0.30;
    return ((x * (A * x + C * B) + D * E) / (x * (A * x + B) + D * F)) - E / F;
}

void main()
{
    const float gamma = 2.2;
    vec3 hdr = texture(hdrBuffer, TexCoords).rgb * 3.0 + vec3(TexCoords, 0.2);
    vec3 x = hdr * (exposure + 0.5);
    vec3 mapped;
    switch (toneMapper) {
    case 1:
        mapped = acesFilm(x);
        break;
    case 2:
        mapped = uncharted2(x * 2.0) / uncharted2(vec3(11.2));
        break;
    default:
        mapped = reinhard(x);
        break;
    }
    mapped = mix(mapped, reinhard(x), 0.25);
    FragColor = vec4(pow(mapped, vec3(1.0 / gamma)), 1.0);
}
