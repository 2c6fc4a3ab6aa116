// exercises: GLSL 4.00 interpolation functions interpolateAtCentroid, interpolateAtOffset (a constant and a computed offset) and interpolateAtSample (sample 0) on float and vector inputs, compared with the plain input (equal on a single-sampled target at the pixel centre)
// pending: E0300 GLSL error: Unknown function 'interpolateAtCentroid'
#version 400 core

in vec2 uv;
in float shade;
out vec4 fragColor;

void main()
{
    vec2 c = interpolateAtCentroid(uv);
    vec2 o = interpolateAtOffset(uv, vec2(0.25, -0.25));
    float so = interpolateAtOffset(shade, vec2(0.0));
    vec2 s = interpolateAtSample(uv, 0);
    vec3 col = vec3(c.x, o.y, so) * 0.6 + vec3(s, shade) * 0.3;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
