// exercises: #version 150 core alpha-tested foliage: the albedo lookup taken before the branch (uniform flow), discard below a uniform cutoff, a second lookup with textureLod after the discard, translucency term from the back light
#version 150 core

uniform sampler2D leafMap;
uniform float cutoff;
uniform vec3 sunColor;

in vec2 uv;
in vec3 normal;
out vec4 fragColor;

void main()
{
    vec4 albedo = texture(leafMap, uv * 1.3);
    if (albedo.a * (0.6 + 0.4 * uv.y) < cutoff * 0.5)
        discard;
    vec3 veins = textureLod(leafMap, uv * 3.0, 1.0).rgb;
    vec3 n = normalize(normal - 0.5 + vec3(0.0, 0.0, 1.0));
    float front = max(dot(n, normalize(vec3(0.3, 0.8, 0.5))), 0.0);
    float back = max(dot(-n, normalize(vec3(0.0, 0.2, -1.0))), 0.0);
    vec3 c = albedo.rgb * (0.2 + front) + sunColor * back * 0.3 + veins * 0.1;
    fragColor = vec4(c, 1.0);
}
