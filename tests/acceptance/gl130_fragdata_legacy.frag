// exercises: GLSL 1.30 still-allowed legacy output gl_FragData[0] (deprecated, not removed, in 1.30) with 1.30 `in` varyings, texture() and a hue-preserving desaturate
#version 130

uniform sampler2D image;
uniform float desaturate;

in vec2 uv;
in vec3 tint;

void main()
{
    vec3 c = texture(image, uv).rgb * (0.5 + tint);
    float m = max(c.r, max(c.g, c.b));
    gl_FragData[0] = vec4(mix(c, vec3(m * 0.8), desaturate), 1.0);
}
