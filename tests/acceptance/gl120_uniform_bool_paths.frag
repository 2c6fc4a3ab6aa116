// exercises: GLSL 1.20 shader permutations by uniform bools and ints (useTexture, useFog, lightingModel), branches on uniforms only so the texture lookups stay in uniform control flow, bool operators on uniforms
#version 120

uniform bool useTexture;
uniform bool useFog;
uniform bool flipV;
uniform int lightingModel;
uniform sampler2D diffuseMap;
uniform vec3 fogColor;

varying vec2 uv;
varying vec3 normal;
varying float depth;

void main()
{
    vec2 t = uv;
    if (flipV && !useFog == false)
        t.y = 1.0 - t.y;
    vec3 albedo = vec3(0.8);
    if (useTexture)
        albedo = texture2D(diffuseMap, t).rgb;
    vec3 n = normalize(normal + vec3(0.0, 0.0, 0.6));
    float light;
    if (lightingModel == 1)
        light = max(n.z, 0.0);
    else if (lightingModel == 2)
        light = 0.5 + 0.5 * n.z;
    else
        light = 1.0;
    vec3 c = albedo * (0.2 + 0.8 * light);
    if (useFog)
        c = mix(c, fogColor, clamp(depth * 0.8, 0.0, 1.0));
    gl_FragColor = vec4(c, 1.0);
}
