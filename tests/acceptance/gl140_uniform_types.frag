// exercises: GLSL 1.40 loose uniforms of every scalar and vector type: bool, bvec2, int, ivec2, ivec3, uint, uvec2, float, vec2, vec4, and a uniform mat3 and mat4, with conversions into a colour
#version 140

uniform bool enabled;
uniform bvec2 flags;
uniform int count;
uniform ivec2 gridSize;
uniform ivec3 offset;
uniform uint mask;
uniform uvec2 cellIndex;
uniform float weight;
uniform vec2 scale;
uniform vec4 tint;
uniform mat3 colorMatrix;
uniform mat4 uvTransform;

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec2 p = (uvTransform * vec4(uv, 0.0, 1.0)).xy * scale * 2.0;
    ivec2 cell = ivec2(p * vec2(gridSize + 2)) + offset.xy;
    int parity = (cell.x + cell.y + count) & 1;
    uint bits = (uint(cell.x) ^ cellIndex.x) & (mask | 2u);
    vec3 c = colorMatrix * tint.rgb * (0.6 + 0.4 * float(parity));
    c += 0.05 * float(bits) + 0.02 * float(offset.z) + 0.05 * float(cellIndex.y);
    if (enabled && any(flags))
        c *= 0.5 + weight;
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
