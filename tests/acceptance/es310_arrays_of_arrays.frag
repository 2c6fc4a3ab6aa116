#version 310 es
// exercises: ESSL 3.10 arrays of arrays: const float[3][3] kernel, nested .length(), a 3x3 convolution with textureOffset-free texel steps
precision mediump float;

uniform sampler2D u_image;
uniform vec2 u_texel;

in vec2 v_uv;
out vec4 o_color;

const float kernel[3][3] = float[3][3](float[3](1.0, 2.0, 1.0), float[3](2.0, 4.0, 2.0), float[3](1.0, 2.0, 1.0));

void main() {
    vec3 sum = vec3(0.0);
    for (int i = 0; i < kernel.length(); i++)
        for (int j = 0; j < kernel[i].length(); j++)
            sum += texture(u_image, v_uv + vec2(float(i - 1), float(j - 1)) * u_texel * 0.01).rgb * kernel[i][j];
    o_color = vec4(sum / 16.0, 1.0);
}
