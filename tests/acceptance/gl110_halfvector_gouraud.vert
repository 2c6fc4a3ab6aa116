// exercises: GLSL 1.10 the fixed-function half vector gl_LightSource[0].halfVector (GL's infinite-viewer half angle) in a per-vertex Blinn-Phong, gl_FrontLightProduct[0].specular, gl_FrontMaterial.shininess, gl_LightSource[0].ambient and diffuse, gl_FrontMaterial.emission and ambient, gl_LightModel.ambient
#version 110

void main()
{
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec3 l = normalize(gl_LightSource[0].position.xyz);
    vec3 h = normalize(gl_LightSource[0].halfVector.xyz);
    float ndotl = max(dot(n, l), 0.0);
    float ndoth = max(dot(n, h), 0.0);
    float spec = ndotl > 0.0 ? pow(ndoth, max(gl_FrontMaterial.shininess, 8.0)) : 0.0;
    vec4 c = gl_FrontMaterial.emission
           + gl_FrontMaterial.ambient * (gl_LightModel.ambient + gl_LightSource[0].ambient)
           + gl_FrontMaterial.diffuse * gl_LightSource[0].diffuse * ndotl;
    gl_FrontColor = vec4(c.rgb, 1.0);
    gl_FrontSecondaryColor = vec4(vec3(spec) * (gl_FrontLightProduct[0].specular.rgb + 0.3), 1.0);
    gl_Position = ftransform();
}
