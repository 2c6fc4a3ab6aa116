// exercises: GLSL 1.20 colour grading on a full-screen quad: brightness, contrast about mid-grey, saturation against luminance, per-channel gamma with pow on a clamped positive base, lift/gamma/gain
#version 120

uniform sampler2D source;
uniform float brightness;
uniform float contrast;
uniform float saturation;
uniform vec3 gamma;
uniform vec3 lift;

varying vec2 uv;

void main()
{
    vec3 c = texture2D(source, uv).rgb;
    c += (brightness - 0.5) * 0.2;
    c = (c - 0.5) * (0.5 + contrast) + 0.5;
    float l = dot(c, vec3(0.2126, 0.7152, 0.0722));
    c = mix(vec3(l), c, saturation * 1.5);
    c = clamp(c, 0.0, 1.0);
    c = pow(c + 0.001, 1.0 / (gamma + 0.5));
    c = c * (1.0 - lift * 0.2) + lift * 0.2;
    gl_FragColor = vec4(c, 1.0);
}
