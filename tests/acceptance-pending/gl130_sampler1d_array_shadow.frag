// exercises: GLSL 1.30 sampler1DArray gradient ramps (texture(sampler1DArray, vec2(u, layer))), sampler1DShadow texture(vec3) comparison, textureSize on a 1D array
// pending: E0206 sampler1DArray / sampler1DShadow are not supported: effects sample sampler2D and samplerCube
#version 130

uniform sampler1DArray ramps;
uniform sampler1DShadow profile;

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 a = texture(ramps, vec2(uv.x, 0.0)).rgb;
    vec3 b = texture(ramps, vec2(uv.x, 1.0)).rgb;
    float lit = texture(profile, vec3(uv.x, 0.0, uv.y));
    float layers = float(textureSize(ramps, 0).y);
    fragColor = vec4(mix(a, b, uv.y) * (0.5 + 0.5 * lit) / max(layers * 0.5, 1.0), 1.0);
}
