// exercises: #version 400 core samplerCubeArray with texture(samplerCubeArray, vec4(dir, layer)) and textureLod, blending two reflection probes by a uniform weight
// pending: E0206 `samplerCubeArray` is not supported: effects sample sampler2D and samplerCube
#version 400 core
uniform samplerCubeArray probes;
uniform float probeBlend;
uniform vec3 cameraPos;

in vec3 vWorldPos;
in vec3 vNormal;
out vec4 FragColor;

void main()
{
    vec3 n = normalize(vNormal - 0.5 + vec3(0.0, 0.0, 0.7));
    vec3 r = reflect(normalize(vWorldPos - cameraPos), n);
    vec3 a = texture(probes, vec4(r, 0.0)).rgb;
    vec3 b = textureLod(probes, vec4(r, 1.0), 1.0).rgb;
    FragColor = vec4(mix(a, b, probeBlend), 1.0);
}
