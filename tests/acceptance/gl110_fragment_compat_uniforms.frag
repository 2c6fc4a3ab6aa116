// exercises: GLSL 1.10 compatibility uniform state read in a fragment shader with user varyings only: gl_NormalMatrix, gl_ModelViewMatrix, gl_TextureMatrix[0], gl_LightSource[0] (position, diffuse, specular), gl_FrontMaterial (diffuse, specular, shininess), gl_LightModel.ambient, gl_Fog.color and density, gl_MaxLights
#version 110

uniform sampler2D tex;

varying vec3 objectNormal;
varying vec3 objectPos;
varying vec2 uv;

void main()
{
    vec3 n = normalize(gl_NormalMatrix * normalize(objectNormal - 0.5 + vec3(0.0, 0.0, 1.0)));
    vec4 eye = gl_ModelViewMatrix * vec4(objectPos - 0.5, 1.0);
    vec3 l = normalize(gl_LightSource[0].position.xyz - eye.xyz * gl_LightSource[0].position.w);
    vec3 v = normalize(-eye.xyz);
    vec3 h = normalize(l + v);
    vec2 st = (gl_TextureMatrix[0] * vec4(uv, 0.0, 1.0)).st;
    vec3 albedo = texture2D(tex, st).rgb * gl_FrontMaterial.diffuse.rgb;
    float diff = max(dot(n, l), 0.0);
    float spec = pow(max(dot(n, h), 0.0), max(gl_FrontMaterial.shininess, 8.0));
    vec3 c = albedo * (gl_LightModel.ambient.rgb + gl_LightSource[0].diffuse.rgb * diff)
           + gl_FrontMaterial.specular.rgb * gl_LightSource[0].specular.rgb * spec;
    float fog = exp(-gl_Fog.density * 0.1 * length(eye.xyz)) * float(gl_MaxLights) / 8.0;
    gl_FragColor = vec4(mix(gl_Fog.color.rgb, clamp(c, 0.0, 1.0), clamp(fog, 0.0, 1.0)), 1.0);
}
