// exercises: GLSL 1.30 per-pixel lighting from the fixed-function state in the fragment stage: gl_LightSource[0].position/diffuse/specular/ambient, gl_FrontMaterial.diffuse/specular/shininess, gl_LightModel.ambient, gl_FrontLightModelProduct.sceneColor, with 1.30 `in` varyings and a user `out`
#version 130

in vec3 eyeNormal;
in vec3 eyePos;
out vec4 fragColor;

void main()
{
    vec3 n = normalize(eyeNormal - 0.5 + vec3(0.0, 0.0, 1.0));
    vec3 p = eyePos - vec3(0.5, 0.5, 2.0);
    vec3 l = normalize(gl_LightSource[0].position.xyz - p * gl_LightSource[0].position.w);
    vec3 v = normalize(-p);
    vec3 r = reflect(-l, n);
    float d = max(dot(n, l), 0.0);
    float s = pow(max(dot(r, v), 0.0), max(gl_FrontMaterial.shininess, 8.0));
    vec4 c = gl_FrontLightModelProduct.sceneColor
           + gl_LightSource[0].ambient * gl_FrontMaterial.ambient
           + gl_LightSource[0].diffuse * gl_FrontMaterial.diffuse * d
           + gl_LightSource[0].specular * gl_FrontMaterial.specular * s
           + gl_LightModel.ambient * 0.2;
    fragColor = vec4(c.rgb, 1.0);
}
