// exercises: GLSL 1.10 thermal-camera false colour: luminance mapped through a piecewise colour ramp of four segments built from clamp and mix (no texture LUT), a const vec3 palette
#version 110

uniform sampler2D image;

varying vec2 uv;

const vec3 C0 = vec3(0.0, 0.0, 0.3);
const vec3 C1 = vec3(0.5, 0.0, 0.6);
const vec3 C2 = vec3(0.9, 0.3, 0.0);
const vec3 C3 = vec3(1.0, 0.9, 0.2);
const vec3 C4 = vec3(1.0, 1.0, 1.0);

void main()
{
    float l = dot(texture2D(image, uv).rgb, vec3(0.2126, 0.7152, 0.0722));
    float x = l * 4.0;
    vec3 c = mix(C0, C1, clamp(x, 0.0, 1.0));
    c = mix(c, C2, clamp(x - 1.0, 0.0, 1.0));
    c = mix(c, C3, clamp(x - 2.0, 0.0, 1.0));
    c = mix(c, C4, clamp(x - 3.0, 0.0, 1.0));
    gl_FragColor = vec4(c, 1.0);
}
