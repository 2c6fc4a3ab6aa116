// exercises: GLSL 1.30 fragment derivatives dFdx, dFdy, fwidth on float, vec2 and vec3 in uniform control flow, an anti-aliased grid line and a flat-shaded normal from derivatives of the position
#version 130

uniform float lineWidth;

in vec3 worldPos;
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec2 g = uv * 6.0;
    vec2 w = fwidth(g);
    vec2 grid = abs(fract(g - 0.5) - 0.5) / w;
    float line = 1.0 - min(min(grid.x, grid.y) / (0.5 + lineWidth), 1.0);

    vec3 dpdx = dFdx(worldPos);
    vec3 dpdy = dFdy(worldPos);
    vec3 n = normalize(cross(dpdx, dpdy) * 400.0 + vec3(0.0, 0.0, 1.0));
    float edge = fwidth(uv.x + uv.y) * 20.0;
    float slope = dFdx(uv.x) * 30.0 + dFdy(uv.y) * 30.0;

    vec3 base = vec3(0.3, 0.5, 0.7) + 0.2 * n;
    vec3 col = mix(base, vec3(1.0), line) + 0.1 * vec3(edge, slope, 0.0);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
