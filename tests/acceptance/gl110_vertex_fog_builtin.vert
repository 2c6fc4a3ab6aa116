// exercises: GLSL 1.10 per-vertex linear fog from the gl_Fog state in the vertex stage (gl_Fog.start, gl_Fog.end, gl_Fog.scale, gl_Fog.color), gl_FogFragCoord from the eye distance, gl_Color into gl_FrontColor already fogged
#version 110

void main()
{
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    float dist = length(eye.xyz);
    gl_FogFragCoord = dist;
    float f = clamp((gl_Fog.end + 2.5 - dist) * gl_Fog.scale, 0.0, 1.0);
    gl_FrontColor = vec4(mix(gl_Fog.color.rgb, gl_Color.rgb, f), gl_Color.a);
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_Position = gl_ProjectionMatrix * eye;
}
