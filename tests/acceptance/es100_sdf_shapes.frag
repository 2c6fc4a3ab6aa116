// exercises: ES 1.00 Shadertoy-style 2D signed distance functions: circle, box (length/max/min of abs), rounded box, segment (clamp of a projection), smooth union with mix/clamp, anti-aliased fill and outline with smoothstep, uResolution aspect, layered colours
#version 100
precision mediump float;

uniform vec2 uResolution;
uniform float uRadius;
uniform vec3 uFill;

varying vec2 vUv;

float sdCircle(vec2 p, float r) { return length(p) - r; }
float sdBox(vec2 p, vec2 b) { vec2 d = abs(p) - b; return length(max(d, 0.0)) + min(max(d.x, d.y), 0.0); }
float sdRoundBox(vec2 p, vec2 b, float r) { return sdBox(p, b - r) - r; }
float sdSegment(vec2 p, vec2 a, vec2 b) {
    vec2 pa = p - a, ba = b - a;
    float h = clamp(dot(pa, ba) / dot(ba, ba), 0.0, 1.0);
    return length(pa - ba * h);
}
float opSmoothUnion(float d1, float d2, float k) {
    float h = clamp(0.5 + 0.5 * (d2 - d1) / k, 0.0, 1.0);
    return mix(d2, d1, h) - k * h * (1.0 - h);
}

void main() {
    float aspect = uResolution.x / max(uResolution.y, 1.0);
    vec2 p = (vUv - 0.5) * vec2(clamp(aspect, 0.5, 2.0), 1.0) * 2.0;
    float d = opSmoothUnion(sdCircle(p - vec2(-0.3, 0.1), 0.2 + 0.2 * uRadius), sdRoundBox(p - vec2(0.35, -0.1), vec2(0.3, 0.2), 0.08), 0.15);
    float seg = sdSegment(p, vec2(-0.7, -0.6), vec2(0.7, 0.55)) - 0.03;
    float aa = 0.01;
    vec3 col = vec3(0.12, 0.13, 0.16) + 0.05 * vec3(vUv, 0.0);
    col = mix(col, uFill, 1.0 - smoothstep(-aa, aa, d));
    col = mix(col, vec3(1.0), 1.0 - smoothstep(-aa, aa, abs(d) - 0.015));
    col = mix(col, vec3(0.9, 0.5, 0.2), 1.0 - smoothstep(-aa, aa, seg));
    col *= 0.85 + 0.15 * cos(d * 40.0);
    gl_FragColor = vec4(col, 1.0);
}
