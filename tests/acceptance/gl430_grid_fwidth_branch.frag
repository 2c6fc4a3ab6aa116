// exercises: #version 430 core anti-aliased grid lines with fwidth inside a branch on a varying distance (divergent, W0030), layout(location) in/out, const float, uniform vec4 colours
#version 430 core
layout(location = 0) in vec3 vWorldPos;
layout(location = 1) in float vViewDistance;
layout(location = 0) out vec4 outColor;

uniform vec4 gridColor;
uniform vec4 groundColor;
uniform float gridSpacing;
uniform float fadeDistance;

const float LINE_WIDTH = 1.0;

void main()
{
    vec4 c = groundColor;
    if (vViewDistance < fadeDistance) {
        vec2 coord = vWorldPos.xz / gridSpacing;
        vec2 grid = abs(fract(coord - 0.5) - 0.5) / fwidth(coord);
        float line = min(grid.x, grid.y);
        float alpha = 1.0 - min(line / LINE_WIDTH, 1.0);
        alpha *= 1.0 - vViewDistance / fadeDistance;
        c = mix(groundColor, gridColor, alpha);
    }
    outColor = c;
}
