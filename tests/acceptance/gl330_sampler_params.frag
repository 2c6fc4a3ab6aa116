// exercises: combined samplers as function parameters (sampler2D and samplerCube, one named `sampler`), helper returning texture(), triplanar mapping
#version 330 core
out vec4 FragColor;

in vec3 WorldPos;
in vec3 WorldNormal;

uniform sampler2D groundTex;
uniform samplerCube irradiance;
uniform float tiling;

vec4 sampleTex(sampler2D t, vec2 uv)
{
    return texture(t, uv);
}

vec3 triplanar(sampler2D sampler, vec3 p, vec3 n)
{
    vec3 w = abs(n);
    w /= (w.x + w.y + w.z);
    vec3 x = sampleTex(sampler, p.yz * tiling).rgb;
    vec3 y = sampleTex(sampler, p.xz * tiling).rgb;
    vec3 z = sampleTex(sampler, p.xy * tiling).rgb;
    return x * w.x + y * w.y + z * w.z;
}

vec3 ambientFrom(samplerCube cube, vec3 n)
{
    return texture(cube, n).rgb;
}

void main()
{
    vec3 n = normalize(WorldNormal);
    vec3 albedo = triplanar(groundTex, WorldPos, n);
    FragColor = vec4(albedo * ambientFrom(irradiance, n), 1.0);
}
