// exercises: .fs extension for a fragment stage, point light with attenuation, texture2D, uniform vec3
#version 120

uniform sampler2D diffuseTex;
uniform vec3 lightPos;
uniform vec3 lightColor;
uniform vec3 attenuation; // constant, linear, quadratic

varying vec3 vNormal;
varying vec3 vWorldPos;
varying vec2 vTex;

void main()
{
    vec3 toLight = lightPos - vWorldPos;
    float d = length(toLight);
    float att = 1.0 / (attenuation.x + attenuation.y * d + attenuation.z * d * d);
    float ndotl = max(dot(normalize(vNormal), toLight / d), 0.0);
    vec3 albedo = texture2D(diffuseTex, vTex).rgb;
    gl_FragColor = vec4(albedo * lightColor * ndotl * att, 1.0);
}
