// exercises: procedural stripes from generated texcoords, fract, step, fwidth-free antialias via smoothstep
#version 140

uniform vec3 stripeColor;
uniform vec3 backColor;
uniform float width;

in vec2 genCoord;

out vec4 fragColor;

void main()
{
    float s = fract(genCoord.s * 10.0);
    float t = smoothstep(0.5 - width, 0.5, s) - smoothstep(0.5, 0.5 + width, s);
    fragColor = vec4(mix(backColor, stripeColor, t), 1.0);
}
