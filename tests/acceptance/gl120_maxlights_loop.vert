// exercises: GLSL 1.20 a loop over all gl_MaxLights fixed-function lights (the unused ones at GL's defaults: black, directional), gl_LightSource[i] indexed by the loop counter, gl_FrontLightProduct[i].ambient/diffuse/specular, gl_FrontMaterial.shininess, gl_FrontSecondaryColor for separate specular
#version 120

void main()
{
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec3 v = normalize(-eye.xyz);
    vec4 diffuse = gl_FrontLightModelProduct.sceneColor;
    vec4 specular = vec4(0.0);
    for (int i = 0; i < gl_MaxLights; ++i) {
        vec4 lp = gl_LightSource[i].position;
        vec3 l = normalize(lp.xyz - eye.xyz * lp.w);
        float ndotl = max(dot(n, l), 0.0);
        diffuse += gl_FrontLightProduct[i].ambient + gl_FrontLightProduct[i].diffuse * ndotl;
        vec3 h = normalize(l + v);
        float s = ndotl > 0.0 ? pow(max(dot(n, h), 0.0), max(gl_FrontMaterial.shininess, 1.0)) : 0.0;
        specular += gl_FrontLightProduct[i].specular * s;
    }
    gl_FrontColor = clamp(diffuse, 0.0, 1.0);
    gl_FrontSecondaryColor = clamp(specular, 0.0, 1.0);
    gl_Position = gl_ProjectionMatrix * eye;
}
