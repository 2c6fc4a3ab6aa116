// exercises: GLSL 1.20 two-sided Gouraud lighting: gl_FrontMaterial and gl_BackMaterial, gl_FrontLightProduct/gl_BackLightProduct, gl_FrontLightModelProduct/gl_BackLightModelProduct, gl_FrontColor/gl_BackColor, gl_FrontSecondaryColor/gl_BackSecondaryColor (separate specular), a loop over two gl_LightSource entries, gl_MultiTexCoord0 to gl_TexCoord[0]
#version 120

const int LIGHTS = 2;

void main()
{
    vec4 eyePos = gl_ModelViewMatrix * gl_Vertex;
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec3 v = normalize(-eyePos.xyz);

    vec4 frontDiffuse = gl_FrontLightModelProduct.sceneColor;
    vec4 backDiffuse = gl_BackLightModelProduct.sceneColor;
    vec4 frontSpecular = vec4(0.0);
    vec4 backSpecular = vec4(0.0);

    for (int i = 0; i < LIGHTS; i++) {
        vec3 l = normalize(gl_LightSource[i].position.xyz - eyePos.xyz * gl_LightSource[i].position.w);
        vec3 h = normalize(l + v);
        float front = max(dot(n, l), 0.0);
        float back = max(dot(-n, l), 0.0);
        frontDiffuse += gl_FrontLightProduct[i].ambient + gl_FrontLightProduct[i].diffuse * front;
        backDiffuse += gl_BackLightProduct[i].ambient + gl_BackLightProduct[i].diffuse * back;
        frontSpecular += gl_FrontLightProduct[i].specular * pow(max(dot(n, h), 0.0), gl_FrontMaterial.shininess) * step(0.0, front);
        backSpecular += gl_BackLightProduct[i].specular * pow(max(dot(-n, h), 0.0), gl_BackMaterial.shininess) * step(0.0, back);
    }

    gl_FrontColor = vec4(frontDiffuse.rgb, gl_FrontMaterial.diffuse.a);
    gl_BackColor = vec4(backDiffuse.rgb, gl_BackMaterial.diffuse.a);
    gl_FrontSecondaryColor = frontSpecular;
    gl_BackSecondaryColor = backSpecular;
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_Position = ftransform();
}
