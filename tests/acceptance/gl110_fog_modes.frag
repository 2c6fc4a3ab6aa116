// exercises: GLSL 1.10 user fog (no gl_Fog): linear, exponential and exp2 fog factors from the eye distance varying, chosen by uniform ints, mixed over a texture
#version 110

uniform sampler2D baseMap;
uniform vec3 fogColor;
uniform float fogDensity;
uniform int fogMode;

varying vec2 uv;
varying float eyeDistance;

void main()
{
    float z = eyeDistance * 3.0;
    float f;
    if (fogMode == 1)
        f = (4.0 - z) / (4.0 - 0.5);                       // linear, start 0.5, end 4
    else if (fogMode == 2)
        f = exp(-fogDensity * z);
    else
        f = exp(-(fogDensity * z) * (fogDensity * z));
    f = clamp(f, 0.0, 1.0);
    vec3 c = texture2D(baseMap, uv).rgb;
    gl_FragColor = vec4(mix(fogColor, c, f), 1.0);
}
