// exercises: #version 150 compatibility: ftransform(), gl_Vertex, gl_Normal, gl_NormalMatrix, gl_ModelViewMatrix, gl_LightSource[0] (position, diffuse, ambient, specular), gl_FrontMaterial, gl_LightModel.ambient, gl_FrontColor written per vertex (Gouraud), gl_MultiTexCoord0 into gl_TexCoord[0]
#version 150 compatibility

void main()
{
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec3 p = vec3(gl_ModelViewMatrix * gl_Vertex);
    vec3 l = normalize(gl_LightSource[0].position.xyz - p * gl_LightSource[0].position.w);
    vec3 v = normalize(-p);
    vec3 h = normalize(l + v);
    float d = max(dot(n, l), 0.0);
    float s = d > 0.0 ? pow(max(dot(n, h), 0.0), max(gl_FrontMaterial.shininess, 1.0)) : 0.0;
    vec4 c = gl_FrontMaterial.emission
           + gl_LightModel.ambient * gl_FrontMaterial.ambient
           + gl_LightSource[0].ambient * gl_FrontMaterial.ambient
           + gl_LightSource[0].diffuse * gl_FrontMaterial.diffuse * d
           + gl_LightSource[0].specular * gl_FrontMaterial.specular * s;
    gl_FrontColor = vec4(c.rgb, 1.0);
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_Position = ftransform();
}
