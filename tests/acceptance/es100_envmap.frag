// exercises: ES 1.00, uniform samplerCube, textureCube, reflect in eye space rotated by uniform mat3 inverse view
#version 100
precision mediump float;

uniform samplerCube u_envMap;
uniform mat3 u_inverseViewRotation;
uniform float u_reflectivity;
uniform vec4 u_baseColor;

varying vec3 v_eyeNormal;
varying vec3 v_eyePosition;

void main()
{
    vec3 r = reflect(normalize(v_eyePosition), normalize(v_eyeNormal));
    vec3 env = textureCube(u_envMap, u_inverseViewRotation * r).rgb;
    gl_FragColor = vec4(mix(u_baseColor.rgb, env, u_reflectivity), u_baseColor.a);
}
