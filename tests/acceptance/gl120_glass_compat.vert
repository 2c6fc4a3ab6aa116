// exercises: GLSL 1.20 glass with compatibility built-ins: eye-space reflection and refraction vectors (refract with a const ratio) written to gl_TexCoord[0] and [1], a Fresnel factor in gl_TexCoord[2].x, gl_NormalMatrix, gl_ModelViewMatrix, then rotated back to world directions by transpose(mat3(...))
#version 120

const float ETA = 0.66;

void main()
{
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    vec3 i = normalize(eye.xyz);
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    mat3 eyeToWorld = transpose(mat3(gl_ModelViewMatrix));
    gl_TexCoord[0] = vec4(eyeToWorld * reflect(i, n), 1.0);
    gl_TexCoord[1] = vec4(eyeToWorld * refract(i, n, ETA), 1.0);
    float f = 0.1 + 0.9 * pow(1.0 - max(dot(-i, n), 0.0), 3.0);
    gl_TexCoord[2] = vec4(f, 0.0, 0.0, 1.0);
    gl_Position = gl_ProjectionMatrix * eye;
}
