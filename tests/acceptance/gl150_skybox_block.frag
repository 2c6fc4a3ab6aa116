// exercises: #version 150 input block carrying a cube-map direction, samplerCube with texture(), blend between two cube maps (day/night)
#version 150

uniform samplerCube dayCube;
uniform samplerCube nightCube;
uniform float blendFactor;

in SkyData {
    vec3 direction;
} sky;

out vec4 fragColor;

void main()
{
    vec3 day = texture(dayCube, sky.direction).rgb;
    vec3 night = texture(nightCube, sky.direction).rgb;
    fragColor = vec4(mix(day, night, blendFactor), 1.0);
}
