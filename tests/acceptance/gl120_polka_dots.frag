// exercises: GLSL 1.20 procedural polka dots on a surface: dot centres from floor, the distance to the centre with a smoothstep edge, alternating row offset with mod, two uniform colours, diffuse light from a varying normal
#version 120

uniform vec3 dotColor;
uniform vec3 baseColor;
uniform float dotSize;

varying vec2 uv;
varying vec3 normal;

void main()
{
    vec2 p = uv * 5.0;
    float row = floor(p.y);
    p.x += mod(row, 2.0) * 0.5;
    vec2 local = fract(p) - 0.5;
    float r = 0.2 + 0.1 * dotSize;
    float inside = 1.0 - smoothstep(r - 0.04, r + 0.04, length(local));
    vec3 n = normalize(normal + vec3(0.0, 0.0, 0.7));
    float light = 0.35 + 0.65 * max(dot(n, normalize(vec3(0.3, 0.5, 1.0))), 0.0);
    gl_FragColor = vec4(mix(baseColor, dotColor + 0.1, inside) * light, 1.0);
}
