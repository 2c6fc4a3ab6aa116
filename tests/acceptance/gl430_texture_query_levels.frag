// exercises: #version 430 core textureQueryLevels on a sampler2D and a samplerCube, textureLod at a roughness-scaled level, reflect(), textureSize on a cube map, glossy environment lookup
#version 430 core
uniform samplerCube environment;
uniform sampler2D roughnessMap;
uniform vec3 cameraPos;

in vec3 WorldPos;
in vec3 Normal;
in vec2 TexCoords;
out vec4 FragColor;

void main()
{
    int cubeLevels = textureQueryLevels(environment);
    int mapLevels = textureQueryLevels(roughnessMap);
    float roughness = textureLod(roughnessMap, TexCoords, 0.0).g;
    vec3 n = normalize(Normal - 0.5 + vec3(0.0, 0.0, 0.8));
    vec3 v = normalize(WorldPos - cameraPos);
    vec3 r = reflect(v, n);
    float lod = roughness * float(cubeLevels - 1);
    vec3 glossy = textureLod(environment, r, lod).rgb;
    float faceSize = float(textureSize(environment, 0).x);
    float info = float(mapLevels) / 8.0 + faceSize / 256.0;
    FragColor = vec4(glossy * 0.85 + info * 0.15, 1.0);
}
