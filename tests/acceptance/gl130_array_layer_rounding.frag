// exercises: GLSL 1.30 sampler2DArray layer selection rules: a fractional layer is rounded to the nearest integer (0.7 -> 1, 0.3 -> 0), layers past either end are clamped (-3.0 -> 0, 9.0 -> last), for texture(), textureLod() and sampler2DArrayShadow texture(vec4)
#version 130

uniform sampler2DArray atlas;
uniform sampler2DArrayShadow shadows;

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 a = texture(atlas, vec3(uv, 0.7)).rgb;           // layer 1
    vec3 b = texture(atlas, vec3(uv, 0.3)).rgb;           // layer 0
    vec3 c = textureLod(atlas, vec3(uv, 9.0), 0.0).rgb;   // clamped to layer 1
    vec3 d = textureLod(atlas, vec3(uv, -3.0), 0.0).rgb;  // clamped to layer 0
    float s = texture(shadows, vec4(uv, 0.8, 0.5));       // layer 1
    float t = texture(shadows, vec4(uv, 7.0, 0.5));       // clamped to layer 1
    vec3 col = (a * 0.3 + b * 0.2 + c * 0.2 + d * 0.1) + vec3(s, t, s * t) * 0.2;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
