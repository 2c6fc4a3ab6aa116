// exercises: GLSL 1.10 fixed-function emulation, per-vertex Blinn-Phong from gl_LightSource[0], gl_FrontMaterial, gl_LightModel.ambient, gl_Vertex, gl_Normal, gl_NormalMatrix, gl_ModelViewMatrix, gl_FrontColor, ftransform()
#version 110

void main()
{
    vec3 normal = normalize(gl_NormalMatrix * gl_Normal);
    vec4 eyePos = gl_ModelViewMatrix * gl_Vertex;

    // directional light when w == 0, positional otherwise
    vec3 lightDir;
    float attenuation = 1.0;
    if (gl_LightSource[0].position.w == 0.0) {
        lightDir = normalize(gl_LightSource[0].position.xyz);
    } else {
        vec3 toLight = gl_LightSource[0].position.xyz - eyePos.xyz;
        float d = length(toLight);
        lightDir = toLight / d;
        attenuation = 1.0 / (gl_LightSource[0].constantAttenuation
                           + gl_LightSource[0].linearAttenuation * d
                           + gl_LightSource[0].quadraticAttenuation * d * d);
    }

    float NdotL = max(dot(normal, lightDir), 0.0);
    vec3 halfVector = normalize(lightDir + vec3(0.0, 0.0, 1.0));
    float NdotH = max(dot(normal, halfVector), 0.0);

    vec4 ambient = gl_FrontMaterial.ambient * gl_LightSource[0].ambient
                 + gl_LightModel.ambient * gl_FrontMaterial.ambient;
    vec4 diffuse = gl_FrontMaterial.diffuse * gl_LightSource[0].diffuse * NdotL;
    vec4 specular = vec4(0.0);
    if (NdotL > 0.0)
        specular = gl_FrontMaterial.specular * gl_LightSource[0].specular
                 * pow(NdotH, gl_FrontMaterial.shininess);

    gl_FrontColor = gl_FrontMaterial.emission + ambient + attenuation * (diffuse + specular);
    gl_Position = ftransform();
}
