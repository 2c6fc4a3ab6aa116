// exercises: sphere-mapped environment lookup with texture2D, blend with base colour via mix
#version 110

uniform sampler2D sphereMap;
uniform vec3 baseColor;
uniform float reflectivity;

varying vec2 sphereCoord;

void main()
{
    vec3 env = texture2D(sphereMap, sphereCoord).rgb;
    gl_FragColor = vec4(mix(baseColor, env, reflectivity), 1.0);
}
