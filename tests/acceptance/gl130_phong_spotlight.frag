// exercises: GLSL 1.30 spotlight with a smooth cone (smoothstep between inner and outer cosines), distance attenuation, Phong specular with reflect(), a diffuse texture
#version 130

uniform sampler2D diffuseMap;
uniform vec3 lightPos;
uniform vec3 spotDir;
uniform float innerCos;
uniform float outerCos;

in vec3 vPos;
in vec3 vNormal;
in vec2 vUV;
out vec4 fragColor;

void main()
{
    vec3 n = normalize(vNormal);
    vec3 toLight = lightPos - vPos;
    float dist = length(toLight);
    vec3 l = toLight / max(dist, 1e-3);
    vec3 sd = normalize(spotDir + vec3(0.0, 0.0, -1.0));
    float theta = dot(-l, sd);
    float cone = smoothstep(min(outerCos, innerCos) - 0.3, max(outerCos, innerCos), theta);
    float att = 1.0 / (1.0 + 0.09 * dist + 0.032 * dist * dist);
    vec3 v = normalize(-vPos);
    vec3 r = reflect(-l, n);
    float diff = max(dot(n, l), 0.0);
    float spec = pow(max(dot(v, r), 0.0), 24.0);
    vec3 albedo = texture(diffuseMap, vUV).rgb;
    vec3 c = albedo * 0.15 + (albedo * diff + vec3(0.4) * spec) * att * (0.3 + 0.7 * cone);
    fragColor = vec4(c, 1.0);
}
