// exercises: ES 1.00, toon shading with quantised diffuse via floor, uniform int band count converted with float()
#version 100
precision mediump float;

uniform vec3 u_lightDir;
uniform vec3 u_color;
uniform int u_bands;

varying vec3 v_normal;

void main()
{
    float d = max(dot(normalize(v_normal), normalize(u_lightDir)), 0.0);
    float bands = float(u_bands);
    d = floor(d * bands) / bands;
    gl_FragColor = vec4(u_color * (0.2 + 0.8 * d), 1.0);
}
