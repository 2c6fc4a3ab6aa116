// exercises: #version 150 compatibility separate specular colour: gl_SecondaryColor attribute, gl_FrontSecondaryColor and gl_BackColor outputs, gl_FrontLightProduct[0] ambient/diffuse/specular, gl_MultiTexCoord0 into gl_TexCoord[0], gl_ModelViewMatrix, ftransform()
#version 150 compatibility

void main()
{
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    vec3 l = normalize(gl_LightSource[0].position.xyz - eye.xyz * gl_LightSource[0].position.w);
    vec3 h = normalize(l + vec3(0.0, 0.0, 1.0));
    float d = max(dot(n, l), 0.0);
    float s = pow(max(dot(n, h), 0.0), 16.0);
    gl_FrontColor = vec4((gl_FrontLightProduct[0].ambient + gl_FrontLightProduct[0].diffuse * d).rgb + 0.1, 1.0);
    gl_BackColor = vec4(0.2, 0.1, 0.1, 1.0);
    gl_FrontSecondaryColor = vec4(gl_FrontLightProduct[0].specular.rgb * s + gl_SecondaryColor.rgb * 0.2, 1.0);
    gl_TexCoord[0] = gl_MultiTexCoord0 * 2.0 - 1.0;
    gl_Position = ftransform();
}
