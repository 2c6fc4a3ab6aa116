// exercises: GLSL 1.10 vertex outputs read back after writing (allowed for varyings and built-in outputs): gl_FrontColor *= ..., gl_TexCoord[0] used to compute gl_TexCoord[1], gl_FogFragCoord read into the colour, gl_Position.w read after the write, a user varying updated in place
#version 110

varying vec3 vTint;

void main()
{
    gl_Position = ftransform();
    gl_FrontColor = gl_Color;
    gl_FrontColor.rgb *= 0.8;
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_TexCoord[1] = gl_TexCoord[0] * vec4(2.0, 2.0, 1.0, 1.0) + vec4(0.1);
    gl_FogFragCoord = length((gl_ModelViewMatrix * gl_Vertex).xyz);
    vTint = vec3(0.5, 0.6, 0.7);
    vTint *= 0.5 + 0.5 * clamp(gl_FogFragCoord / gl_Position.w, 0.0, 1.0);
    gl_FrontColor.a = clamp(gl_FogFragCoord * 0.25, 0.0, 1.0);
}
