// exercises: GLSL 1.20 world-space cube-map reflection with textureCube, Schlick-style Fresnel from an eye-space rim term, hemisphere ambient from the world normal, uniform samplerCube
#version 120

uniform samplerCube envMap;
uniform vec3 baseColor;
uniform float reflectivity;

varying vec3 reflectDir;
varying vec3 worldNormal;
varying float diffuse;
varying float rim;

void main()
{
    vec3 env = textureCube(envMap, normalize(reflectDir)).rgb;
    vec3 n = normalize(worldNormal);
    float sky = 0.5 + 0.5 * n.y;
    float fresnel = reflectivity + (1.0 - reflectivity) * pow(rim, 5.0);
    vec3 color = mix(baseColor * (0.2 * sky + 0.8 * diffuse), env, clamp(fresnel, 0.0, 1.0));
    gl_FragColor = vec4(color, 1.0);
}
