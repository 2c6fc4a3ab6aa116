// exercises: gloss map masking a cube-map reflection, sampler2D/samplerCube as function parameters in 1.20, textureCube, uniform float initialiser
#version 120

uniform sampler2D diffuseMap;
uniform sampler2D glossMap;
uniform samplerCube envMap;
uniform float reflectionStrength = 0.6;

varying vec2 uv;
varying vec3 worldNormal;
varying vec3 viewVec; // surface -> eye, world space

vec3 sampleRGB(sampler2D tex, vec2 coord)
{
    return texture2D(tex, coord).rgb;
}

vec3 sampleEnv(samplerCube cube, vec3 n, vec3 v)
{
    return textureCube(cube, reflect(-v, n)).rgb;
}

void main()
{
    vec3 n = normalize(worldNormal);
    vec3 v = normalize(viewVec);
    vec3 albedo = sampleRGB(diffuseMap, uv);
    float gloss = texture2D(glossMap, uv).r;
    vec3 env = sampleEnv(envMap, n, v);
    gl_FragColor = vec4(albedo + env * gloss * reflectionStrength, 1.0);
}
