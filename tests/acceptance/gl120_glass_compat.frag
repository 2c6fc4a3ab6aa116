// exercises: GLSL 1.20 two textureCube lookups on gl_TexCoord[0].xyz and gl_TexCoord[1].xyz mixed by a Fresnel factor from gl_TexCoord[2].x
#version 120

uniform samplerCube environment;

void main()
{
    vec3 reflected = textureCube(environment, gl_TexCoord[0].xyz).rgb;
    vec3 refracted = textureCube(environment, gl_TexCoord[1].xyz).rgb;
    gl_FragColor = vec4(mix(refracted, reflected, clamp(gl_TexCoord[2].x, 0.0, 1.0)), 1.0);
}
