#version 300 es
// exercises: ES 3.00 exponential fog (no uniform initialisers in ES), mix/exp/clamp, mediump precision
precision mediump float;

uniform sampler2D diffuse;
uniform vec3 fogColor;
uniform float fogDensity;
uniform vec3 lightDirection;

in vec2 vTexcoord;
in vec3 vNormal;
in float vFogDistance;

out vec4 outColor;

void main()
{
    float light = max(dot(normalize(vNormal), -normalize(lightDirection)), 0.0) * 0.8 + 0.2;
    vec4 c = texture(diffuse, vTexcoord);
    c.rgb *= light;
    float fog = 1.0 - exp(-fogDensity * vFogDistance);
    outColor = vec4(mix(c.rgb, fogColor, clamp(fog, 0.0, 1.0)), c.a);
}
