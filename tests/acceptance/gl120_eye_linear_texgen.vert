// exercises: GLSL 1.20 eye-linear texture generation done by hand in the vertex shader (user plane uniforms in place of gl_EyePlaneS/T), gl_TextureMatrix[1] applied to the generated coordinate, projective coordinates in gl_TexCoord[1]
#version 120

uniform vec4 planeS;
uniform vec4 planeT;

void main()
{
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    vec4 gen = vec4(dot(eye, planeS), dot(eye, planeT), 0.0, 1.0 + 0.25 * eye.y);
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_TexCoord[1] = gl_TextureMatrix[1] * gen;
    gl_Position = gl_ProjectionMatrix * eye;
}
