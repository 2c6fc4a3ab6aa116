// exercises: #version 450 core dFdxFine/dFdyFine/dFdxCoarse/dFdyCoarse and fwidthFine/fwidthCoarse in uniform control flow, a facet normal from cross(dFdx(p), dFdy(p)), anti-aliased grid lines
#version 450 core
uniform vec3 lightDir;

in vec3 vPos;
in vec2 vUv;
layout(location = 0) out vec4 outColor;

void main()
{
    vec3 dx = dFdxFine(vPos) * 48.0;
    vec3 dy = dFdyFine(vPos) * 48.0;
    vec3 facet = normalize(cross(dx, dy) + vec3(0.0, 0.0, 0.2));
    vec2 coarse = vec2(length(dFdxCoarse(vUv)), length(dFdyCoarse(vUv))) * 24.0;

    vec2 grid = vUv * 6.0;
    vec2 w = fwidthFine(grid);
    vec2 wc = fwidthCoarse(grid);
    vec2 line = smoothstep(vec2(0.0), 1.5 * w, abs(fract(grid) - 0.5) * 2.0 - 0.2);
    float lines = 1.0 - min(line.x, line.y) * 0.5;

    vec3 l = normalize(lightDir + vec3(0.3, 0.3, 1.0));
    float diff = abs(dot(facet, l)) * 0.6 + 0.2;
    float slope = clamp(0.5 + dFdyFine(vUv.y) * 12.0 - dFdxCoarse(vPos.x) * 6.0, 0.0, 1.0);
    outColor = vec4(vec3(diff) * lines + vec3(coarse, length(wc) * 4.0) * 0.2 + vec3(0.0, slope * 0.3, 0.0), 1.0);
}
