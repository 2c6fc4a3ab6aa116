// exercises: GLSL 1.30 fog lab: linear, exponential and exponential-squared fog factors selected by a uniform int in a switch, height fog with exp(), fog colour mixed with a lit texture
#version 130

uniform sampler2D albedo;
uniform vec3 fogColor;
uniform float fogDensity;
uniform int fogMode;

in vec3 eyePos;
in vec2 uv;
out vec4 fragColor;

void main()
{
    float dist = length(eyePos * 4.0);
    float f;
    switch (fogMode) {
    case 1:
        f = clamp((5.0 - dist) / (5.0 - 0.5), 0.0, 1.0);
        break;
    case 2:
        f = exp(-fogDensity * dist);
        break;
    default:
        f = exp(-pow(fogDensity * dist, 2.0));
        break;
    }
    float height = exp(-max(eyePos.y * 3.0, 0.0));
    f = clamp(f * (0.5 + 0.5 * height), 0.0, 1.0);
    vec3 c = texture(albedo, uv).rgb;
    fragColor = vec4(mix(fogColor, c, f), 1.0);
}
