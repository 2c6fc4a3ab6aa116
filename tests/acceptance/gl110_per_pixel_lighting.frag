// exercises: GLSL 1.10 per-pixel Phong with gl_FrontLightModelProduct.sceneColor, gl_FrontLightProduct[0].ambient/diffuse/specular, gl_FrontMaterial.shininess, gl_TexCoord[0] with texture2D (GL_MODULATE)
#version 110

uniform sampler2D colorMap;

varying vec3 normal;
varying vec3 lightDir;
varying vec3 eyeVec;

void main()
{
    vec4 finalColor = gl_FrontLightModelProduct.sceneColor + gl_FrontLightProduct[0].ambient;

    vec3 N = normalize(normal);
    vec3 L = normalize(lightDir);
    float lambertTerm = dot(N, L);

    if (lambertTerm > 0.0) {
        finalColor += gl_FrontLightProduct[0].diffuse * lambertTerm;
        vec3 E = normalize(eyeVec);
        vec3 R = reflect(-L, N);
        float specular = pow(max(dot(R, E), 0.0), gl_FrontMaterial.shininess);
        finalColor += gl_FrontLightProduct[0].specular * specular;
    }

    gl_FragColor = finalColor * texture2D(colorMap, gl_TexCoord[0].st);
}
