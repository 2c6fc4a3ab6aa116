// exercises: GLSL 1.10 textureCube on gl_TexCoord[0].xyz (the generated reflection vector), tinted by gl_Color
#version 110

uniform samplerCube envMap;

void main()
{
    vec3 env = textureCube(envMap, gl_TexCoord[0].xyz).rgb;
    gl_FragColor = vec4(env * (0.5 + 0.5 * gl_Color.rgb), 1.0);
}
