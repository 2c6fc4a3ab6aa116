// exercises: GLSL 1.20 per-pixel spotlight from gl_LightSource[0].spotDirection, spotCosCutoff, spotExponent and halfVector, attenuation factors, gl_FrontMaterial, gl_FrontLightModelProduct.sceneColor, gl_FrontLightProduct[0]
#version 120

varying vec3 normal;
varying vec3 lightDir;
varying vec3 eyeVec;

void main()
{
    vec4 color = gl_FrontLightModelProduct.sceneColor;
    vec3 N = normalize(normal);
    float dist = length(lightDir);
    vec3 L = lightDir / dist;

    float spotEffect = dot(normalize(gl_LightSource[0].spotDirection), -L);
    if (spotEffect > gl_LightSource[0].spotCosCutoff) {
        spotEffect = pow(spotEffect, gl_LightSource[0].spotExponent);
        float att = spotEffect / (gl_LightSource[0].constantAttenuation
                                + gl_LightSource[0].linearAttenuation * dist
                                + gl_LightSource[0].quadraticAttenuation * dist * dist);
        float NdotL = max(dot(N, L), 0.0);
        color += att * (gl_FrontLightProduct[0].diffuse * NdotL + gl_FrontLightProduct[0].ambient);
        float NdotHV = max(dot(N, normalize(gl_LightSource[0].halfVector.xyz)), 0.0);
        color += att * gl_FrontMaterial.specular * gl_LightSource[0].specular * pow(NdotHV, gl_FrontMaterial.shininess);
    }
    gl_FragColor = color;
}
