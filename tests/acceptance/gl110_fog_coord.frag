// exercises: GLSL 1.10 fragment fog from the gl_Fog state (density, start, scale, color) and gl_FogFragCoord, exp2 fog, separate specular from gl_SecondaryColor, clamp
#version 110

uniform int fogMode; // 0 linear, 1 exp, 2 exp2

void main()
{
    float z = gl_FogFragCoord;
    float fogFactor;
    if (fogMode == 0)
        fogFactor = (gl_Fog.end - z) * gl_Fog.scale;
    else if (fogMode == 1)
        fogFactor = exp(-gl_Fog.density * z);
    else
        fogFactor = exp(-gl_Fog.density * gl_Fog.density * z * z);
    fogFactor = clamp(fogFactor, 0.0, 1.0);

    vec4 color = gl_Color + vec4(gl_SecondaryColor.rgb, 0.0);
    gl_FragColor = vec4(mix(gl_Fog.color.rgb, color.rgb, fogFactor), color.a);
}
