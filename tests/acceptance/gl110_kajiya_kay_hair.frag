// exercises: GLSL 1.10 Kajiya-Kay anisotropic hair shading: tangent-based diffuse and specular (sqrt(1 - dot(T, H)^2) clamped non-negative), a shifted tangent from a texture, two specular lobes
#version 110

uniform sampler2D shiftMap;
uniform vec3 hairColor;

varying vec3 tangent;
varying vec3 normal;
varying vec2 uv;

float strandSpecular(vec3 t, vec3 h, float exponent)
{
    float th = dot(t, h);
    float sinTH = sqrt(max(1.0 - th * th, 0.0));
    return pow(sinTH, exponent);
}

void main()
{
    vec3 n = normalize(normal + vec3(0.0, 0.0, 1.0));
    vec3 t = normalize(tangent - 0.5 + vec3(1.0, 0.0, 0.0));
    float shift = texture2D(shiftMap, uv).r - 0.5;
    vec3 t1 = normalize(t + n * (shift * 0.3 + 0.1));
    vec3 t2 = normalize(t + n * (shift * 0.3 - 0.1));
    vec3 l = normalize(vec3(0.3, 0.6, 1.0));
    vec3 v = vec3(0.0, 0.0, 1.0);
    vec3 h = normalize(l + v);
    float diffuse = clamp(mix(0.25, 1.0, dot(n, l)), 0.0, 1.0);
    float s1 = strandSpecular(t1, h, 80.0);
    float s2 = strandSpecular(t2, h, 20.0) * 0.4;
    vec3 c = (hairColor + 0.2) * diffuse * 0.7 + vec3(0.3 * s1) + hairColor * s2;
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
