#version 300 es
// exercises: ESSL 3.00 FXAA-style post-process on a full-screen quad as FXAA writes it: every tap with textureLod(…, 0.0) (dependent reads without implicit LOD), luma from five taps at one-texel offsets, edge direction from luma gradients, clamped search span, min/max luma range test with smoothstep instead of a branch
precision highp float;

uniform sampler2D u_frame;
uniform vec2 u_resolution;

in vec2 v_uv;
out vec4 o_color;

float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }

void main()
{
    vec2 texel = 1.0 / max(u_resolution, vec2(64.0));
    vec3 rgbM = textureLod(u_frame, v_uv, 0.0).rgb;
    vec3 rgbNW = textureLod(u_frame, v_uv + vec2(-1.0, -1.0) * texel, 0.0).rgb;
    vec3 rgbNE = textureLod(u_frame, v_uv + vec2(1.0, -1.0) * texel, 0.0).rgb;
    vec3 rgbSW = textureLod(u_frame, v_uv + vec2(-1.0, 1.0) * texel, 0.0).rgb;
    vec3 rgbSE = textureLod(u_frame, v_uv + vec2(1.0, 1.0) * texel, 0.0).rgb;
    float lM = luma(rgbM), lNW = luma(rgbNW), lNE = luma(rgbNE), lSW = luma(rgbSW), lSE = luma(rgbSE);
    float lMin = min(lM, min(min(lNW, lNE), min(lSW, lSE)));
    float lMax = max(lM, max(max(lNW, lNE), max(lSW, lSE)));
    vec2 dir = vec2(-((lNW + lNE) - (lSW + lSE)), (lNW + lSW) - (lNE + lSE));
    float reduce = max((lNW + lNE + lSW + lSE) * 0.03125, 1.0 / 128.0);
    float rcpMin = 1.0 / (min(abs(dir.x), abs(dir.y)) + reduce);
    dir = clamp(dir * rcpMin, vec2(-8.0), vec2(8.0)) * texel;
    vec3 rgbA = 0.5 * (textureLod(u_frame, v_uv + dir * (1.0 / 3.0 - 0.5), 0.0).rgb +
                       textureLod(u_frame, v_uv + dir * (2.0 / 3.0 - 0.5), 0.0).rgb);
    vec3 rgbB = rgbA * 0.5 + 0.25 * (textureLod(u_frame, v_uv - dir * 0.5, 0.0).rgb +
                                     textureLod(u_frame, v_uv + dir * 0.5, 0.0).rgb);
    float lB = luma(rgbB);
    float inRange = smoothstep(lMin - 0.01, lMin, lB) * (1.0 - smoothstep(lMax, lMax + 0.01, lB));
    o_color = vec4(mix(rgbA, rgbB, inRange), 1.0);
}
