// exercises: uniform samplerCube, textureCube, mix with uniform float
#version 120

uniform samplerCube envMap;
uniform vec3 surfaceColor;
uniform float mixRatio;

varying vec3 reflectDir;

void main()
{
    vec3 env = textureCube(envMap, reflectDir).rgb;
    gl_FragColor = vec4(mix(surfaceColor, env, mixRatio), 1.0);
}
