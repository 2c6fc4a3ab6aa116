// exercises: GLSL 1.10 tangent-space normal mapping with gl_LightSource[0] ambient/diffuse/specular, gl_FrontMaterial, gl_LightModel.ambient, gl_TexCoord[0], a radius-based attenuation uniform, texture2D on two maps
#version 110

uniform sampler2D colorMap;
uniform sampler2D normalMap;
uniform float invRadius;

varying vec3 lightVec;
varying vec3 eyeVec;

void main()
{
    float distSqr = dot(lightVec, lightVec);
    float att = clamp(1.0 - invRadius * sqrt(distSqr), 0.0, 1.0);
    vec3 lVec = lightVec * inversesqrt(distSqr);
    vec3 vVec = normalize(eyeVec);

    vec4 base = texture2D(colorMap, gl_TexCoord[0].st);
    vec3 bump = normalize(texture2D(normalMap, gl_TexCoord[0].st).xyz * 2.0 - 1.0);

    vec4 vAmbient = gl_LightSource[0].ambient * gl_FrontMaterial.ambient + gl_LightModel.ambient;
    float diffuse = max(dot(lVec, bump), 0.0);
    vec4 vDiffuse = gl_LightSource[0].diffuse * gl_FrontMaterial.diffuse * diffuse;
    float specular = pow(clamp(dot(reflect(-lVec, bump), vVec), 0.0, 1.0), gl_FrontMaterial.shininess);
    vec4 vSpecular = gl_LightSource[0].specular * gl_FrontMaterial.specular * specular;

    gl_FragColor = (vAmbient * base + vDiffuse * base + vSpecular) * att;
}
