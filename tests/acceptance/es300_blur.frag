#version 300 es
// exercises: ES 3.00 post-processing blur, uniform float weights[5] array, uniform bool horizontal, textureSize on sampler2D
precision mediump float;

uniform sampler2D image;
uniform bool horizontal;
uniform float weights[5];

in vec2 uv;

out vec4 fragColor;

void main()
{
    vec2 texel = 1.0 / vec2(textureSize(image, 0));
    vec2 dir = horizontal ? vec2(texel.x, 0.0) : vec2(0.0, texel.y);
    vec3 result = texture(image, uv).rgb * weights[0];
    for (int i = 1; i < 5; ++i) {
        result += texture(image, uv + dir * float(i)).rgb * weights[i];
        result += texture(image, uv - dir * float(i)).rgb * weights[i];
    }
    fragColor = vec4(result, 1.0);
}
