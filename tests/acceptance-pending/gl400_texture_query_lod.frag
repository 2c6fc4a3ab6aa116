// exercises: #version 400 core textureQueryLod (the mip level the hardware would pick, x = level used, y = relative LOD) driving a mip-level visualisation, textureLod at the queried level
// pending: E0300 GLSL error: Unknown function 'textureQueryLod'
#version 400 core
uniform sampler2D albedoMap;
in vec2 vUv;
out vec4 FragColor;

void main()
{
    vec2 lod = textureQueryLod(albedoMap, vUv * 4.0);
    vec3 c = textureLod(albedoMap, vUv * 4.0, lod.x).rgb;
    vec3 ramp = vec3(lod.y / 4.0, 1.0 - lod.y / 4.0, 0.3);
    FragColor = vec4(mix(c, ramp, 0.3), 1.0);
}
