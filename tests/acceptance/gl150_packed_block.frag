// exercises: GLSL 1.50 layout(packed) uniform block (implementation-chosen layout, queried by the application), a std140 block beside it, members read through both
#version 150

layout(packed) uniform Tweaks {
    float contrast;
    vec3 shadowTint;
};

layout(std140) uniform Frame {
    vec4 vignetteColor;
};

uniform sampler2D image;

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 c = texture(image, uv).rgb;
    c = (c - 0.5) * (1.0 + contrast) + 0.5;
    c = mix(c, c * (shadowTint + 0.5), 1.0 - c);
    float v = smoothstep(0.3, 0.8, distance(uv, vec2(0.5)));
    fragColor = vec4(clamp(mix(c, vignetteColor.rgb, v * 0.5), 0.0, 1.0), 1.0);
}
