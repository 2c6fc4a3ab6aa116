// exercises: GLSL 1.10 per-vertex spotlight from the fixed-function light state: gl_LightSource[0] position, spotDirection, spotCosCutoff, spotCutoff, spotExponent and attenuation, gl_FrontLightProduct[0], gl_FrontLightModelProduct.sceneColor, gl_FrontColor
#version 110

void main()
{
    vec3 eye = vec3(gl_ModelViewMatrix * gl_Vertex);
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec3 toLight = gl_LightSource[0].position.xyz - eye * gl_LightSource[0].position.w;
    float d = length(toLight);
    vec3 l = toLight / d;

    float spot = 1.0;
    if (gl_LightSource[0].spotCutoff < 180.0) {          // 180: not a spotlight
        float cosAngle = dot(-l, normalize(gl_LightSource[0].spotDirection));
        spot = cosAngle >= gl_LightSource[0].spotCosCutoff
             ? pow(max(cosAngle, 0.001), gl_LightSource[0].spotExponent) : 0.0;
    }
    float att = spot / (gl_LightSource[0].constantAttenuation
                      + gl_LightSource[0].linearAttenuation * d
                      + gl_LightSource[0].quadraticAttenuation * d * d);
    float ndotl = max(dot(n, l), 0.0);
    vec4 c = gl_FrontLightModelProduct.sceneColor
           + att * (gl_FrontLightProduct[0].ambient + gl_FrontLightProduct[0].diffuse * ndotl);
    gl_FrontColor = clamp(c, 0.0, 1.0);
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_Position = ftransform();
}
