// exercises: #version 150 compatibility fog: gl_FogFragCoord written from the eye-space distance, gl_ModelViewMatrix, gl_FrontColor from gl_Color, ftransform()
#version 150 compatibility

void main()
{
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    gl_FogFragCoord = length(eye.xyz);
    gl_FrontColor = gl_Color * 0.8 + 0.2;
    gl_Position = ftransform();
}
