// exercises: GLSL 1.30 dissolve effect: discard on a noise texture read, then texture() after the discard (helper invocations keep it uniform: no W0030), glowing burn edge with smoothstep, uniform float threshold
#version 130

uniform sampler2D diffuseMap;
uniform sampler2D noiseMap;
uniform float threshold;
uniform vec3 burnColor;

in vec2 texCoord;
in vec3 normal;

out vec4 fragColor;

void main()
{
    float noise = texture(noiseMap, texCoord).r;
    if (noise < threshold)
        discard;

    vec4 base = texture(diffuseMap, texCoord);
    float edge = 1.0 - smoothstep(0.0, 0.05, noise - threshold);
    float light = 0.3 + 0.7 * max(normalize(normal).y, 0.0);
    fragColor = vec4(mix(base.rgb * light, burnColor, edge), base.a);
}
