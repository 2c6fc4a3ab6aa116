// exercises: GLSL 1.20 hardware instancing through texture-coordinate sets: a per-instance world matrix in gl_MultiTexCoord4..6 (rows), an instance tint in gl_MultiTexCoord7, gl_ModelViewProjectionMatrix as view-projection, gl_MultiTexCoord0 to gl_TexCoord[0], gl_FrontColor
#version 120

uniform vec3 lightDirection; // world space

void main()
{
    mat4 world = mat4(gl_MultiTexCoord4, gl_MultiTexCoord5, gl_MultiTexCoord6, vec4(0.0, 0.0, 0.0, 1.0));
    world = transpose(world);
    vec4 worldPos = world * gl_Vertex;
    vec3 worldNormal = normalize(mat3(world) * gl_Normal);

    float ndotl = max(dot(worldNormal, normalize(lightDirection)), 0.0);
    gl_FrontColor = vec4(gl_MultiTexCoord7.rgb * (0.3 + 0.7 * ndotl), 1.0);
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_Position = gl_ModelViewProjectionMatrix * worldPos;
}
