// exercises: GLSL 1.30 discard inside a user function called from main (a clip-by-circle helper), the lookup done with textureLod after the call, a return value from the same helper
#version 130

uniform sampler2D image;
uniform float radius;

in vec2 uv;
out vec4 fragColor;

float clipToCircle(vec2 p, float r)
{
    float d = length(p - 0.5);
    if (d > r)
        discard;
    return d / r;
}

void main()
{
    float t = clipToCircle(uv, 0.25 + radius * 0.3);
    vec3 c = textureLod(image, uv, 0.0).rgb;
    fragColor = vec4(c * (1.0 - 0.6 * t * t), 1.0);
}
