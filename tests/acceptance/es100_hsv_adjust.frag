// exercises: ES 1.00 colour-space conversions in a post-process: branchless rgb2hsv/hsv2rgb (step, mix, vec4 swizzle shuffles, abs, fract, clamp), hue rotation and saturation/value adjustment by uniforms, texture2D input
#version 100
precision mediump float;

uniform sampler2D u_image;
uniform float u_hueShift;
uniform float u_saturation;

varying vec2 v_uv;

vec3 rgb2hsv(vec3 c) {
    vec4 K = vec4(0.0, -1.0 / 3.0, 2.0 / 3.0, -1.0);
    vec4 p = mix(vec4(c.bg, K.wz), vec4(c.gb, K.xy), step(c.b, c.g));
    vec4 q = mix(vec4(p.xyw, c.r), vec4(c.r, p.yzx), step(p.x, c.r));
    float d = q.x - min(q.w, q.y);
    float e = 1.0e-4;
    return vec3(abs(q.z + (q.w - q.y) / (6.0 * d + e)), d / (q.x + e), q.x);
}

vec3 hsv2rgb(vec3 c) {
    vec4 K = vec4(1.0, 2.0 / 3.0, 1.0 / 3.0, 3.0);
    vec3 p = abs(fract(c.xxx + K.xyz) * 6.0 - K.www);
    return c.z * mix(K.xxx, clamp(p - K.xxx, 0.0, 1.0), c.y);
}

void main() {
    vec3 c = texture2D(u_image, v_uv).rgb * 0.9 + 0.05;
    vec3 hsv = rgb2hsv(c);
    hsv.x = fract(hsv.x + u_hueShift * v_uv.x);
    hsv.y = clamp(hsv.y * (0.5 + u_saturation), 0.0, 1.0);
    hsv.z = hsv.z * (0.8 + 0.2 * v_uv.y);
    gl_FragColor = vec4(hsv2rgb(hsv), 1.0);
}
