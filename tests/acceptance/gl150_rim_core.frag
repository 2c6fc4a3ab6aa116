// exercises: #version 150 core rim lighting: rim = pow(1 - N.V, power) with a clamped base, smoothstep-shaped rim band, a texture with an emissive rim colour, exponent from a uniform
#version 150 core

uniform sampler2D albedo;
uniform vec3 rimColor;
uniform float rimPower;

in vec3 worldNormal;
in vec3 toEye;
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 n = normalize(worldNormal);
    vec3 v = normalize(toEye);
    float nv = clamp(dot(n, v), 0.0, 1.0);
    float rim = pow(1.0 - nv, 1.0 + rimPower * 4.0);
    rim = smoothstep(0.0, 0.6, rim);
    vec3 base = texture(albedo, uv).rgb * (0.3 + 0.7 * nv);
    fragColor = vec4(base + rimColor * rim, 1.0);
}
