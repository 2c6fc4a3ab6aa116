// exercises: #version 150 core, input block without instance name (members used directly), range-based fog with length()
#version 150 core

uniform sampler2D diffuseMap;
uniform vec3 fogColor;
uniform float fogNear;
uniform float fogFar;

in VertexData {
    vec3 viewPosition;
    vec2 texCoord;
};

out vec4 fragColor;

void main()
{
    vec4 albedo = texture(diffuseMap, texCoord);
    float dist = length(viewPosition);
    float fogAmount = smoothstep(fogNear, fogFar, dist);
    fragColor = vec4(mix(albedo.rgb, fogColor, fogAmount), albedo.a);
}
