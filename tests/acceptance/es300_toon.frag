#version 300 es
// exercises: ES 3.00 toon shading with a 1D ramp texture (sampler2D at v = 0.5), rim light, uniform float rimPower
precision mediump float;

uniform sampler2D rampTexture;
uniform vec3 lightDir;
uniform vec3 baseColor;
uniform float rimPower;

in vec3 vNormal;
in vec3 vViewDir;

out vec4 fragColor;

void main()
{
    vec3 n = normalize(vNormal);
    float ndotl = dot(n, normalize(-lightDir)) * 0.5 + 0.5;
    vec3 ramp = texture(rampTexture, vec2(ndotl, 0.5)).rgb;
    float rim = pow(1.0 - max(dot(n, normalize(vViewDir)), 0.0), rimPower);
    fragColor = vec4(baseColor * ramp + vec3(rim * 0.3), 1.0);
}
