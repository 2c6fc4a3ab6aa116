// exercises: #version 150 compatibility fog in the fragment stage: gl_FogFragCoord, gl_Fog.density/start/end/scale/color with linear, exp and exp2 factors (GL's initial fog state), gl_Color
#version 150 compatibility

void main()
{
    float z = gl_FogFragCoord;
    float linearFog = clamp((gl_Fog.end - z) * gl_Fog.scale, 0.0, 1.0);
    float expFog = clamp(exp(-gl_Fog.density * z * 0.3), 0.0, 1.0);
    float exp2Fog = clamp(exp(-pow(gl_Fog.density * z * 0.3, 2.0)), 0.0, 1.0);
    float f = (linearFog + expFog + exp2Fog) / 3.0;
    vec3 fogColor = gl_Fog.color.rgb + vec3(0.5, 0.6, 0.7);
    gl_FragColor = vec4(mix(fogColor, gl_Color.rgb, f), 1.0);
}
