#version 300 es
// exercises: ESSL 3.00 Sobel edge detection post-process: 3x3 neighbourhood via texelFetch on an ivec2 from gl_FragCoord-independent uv, const mat3 kernels indexed [col][row] in nested constant loops, length of the gradient, edge overlay with smoothstep
precision highp float;
precision highp int;

uniform sampler2D u_image;
uniform vec3 u_edgeColor;

in vec2 v_uv;
out vec4 o_color;

const mat3 Gx = mat3(-1.0, -2.0, -1.0, 0.0, 0.0, 0.0, 1.0, 2.0, 1.0);
const mat3 Gy = mat3(-1.0, 0.0, 1.0, -2.0, 0.0, 2.0, -1.0, 0.0, 1.0);

void main() {
    ivec2 size = textureSize(u_image, 0);
    ivec2 p = clamp(ivec2(v_uv * vec2(size)), ivec2(1), size - 2);
    float gx = 0.0, gy = 0.0;
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            vec3 s = texelFetch(u_image, p + ivec2(i - 1, j - 1), 0).rgb;
            float l = dot(s, vec3(0.299, 0.587, 0.114));
            gx += Gx[i][j] * l;
            gy += Gy[i][j] * l;
        }
    }
    float edge = smoothstep(0.2, 0.6, length(vec2(gx, gy)));
    vec3 base = texelFetch(u_image, p, 0).rgb;
    o_color = vec4(mix(base * 0.8, u_edgeColor, edge), 1.0);
}
