// exercises: GLSL 1.40 colour grading: saturation via mix with luminance, contrast around mid-grey, lift/gamma/gain with pow on clamped positive values, hue rotation with a mat3 built from cos/sin of a uniform angle
#version 140

uniform sampler2D image;
uniform float saturation;
uniform float contrast;
uniform vec3 lift;
uniform vec3 gain;
uniform float hue;

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 c = texture(image, uv).rgb;
    float l = dot(c, vec3(0.2126, 0.7152, 0.0722));
    c = mix(vec3(l), c, saturation * 2.0);
    c = (c - 0.5) * (0.5 + contrast) + 0.5;
    c = clamp(c * gain * 1.5 + lift * 0.2, 0.001, 1.0);
    c = pow(c, vec3(0.9));
    float cs = cos(hue), sn = sin(hue);
    const vec3 k = vec3(0.57735);
    mat3 rot = mat3(cs) + (1.0 - cs) * mat3(k * k.x, k * k.y, k * k.z)
             + sn * mat3(0.0, k.z, -k.y, -k.z, 0.0, k.x, k.y, -k.x, 0.0);
    fragColor = vec4(clamp(rot * c, 0.0, 1.0), 1.0);
}
