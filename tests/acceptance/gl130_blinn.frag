// exercises: Blinn-Phong with half vector, texture(), uniform bool toggling specular, user out vec4
#version 130

uniform sampler2D diffuseMap;
uniform vec3 lightPos;
uniform vec3 viewPos;
uniform vec3 lightColor;
uniform float shininess;
uniform bool blinn;

in vec3 fragPos;
in vec3 fragNormal;
in vec2 fragUV;

out vec4 outColor;

void main()
{
    vec3 albedo = texture(diffuseMap, fragUV).rgb;
    vec3 n = normalize(fragNormal);
    vec3 l = normalize(lightPos - fragPos);
    vec3 v = normalize(viewPos - fragPos);

    vec3 ambient = 0.05 * albedo;
    vec3 diffuse = max(dot(l, n), 0.0) * albedo * lightColor;

    float spec;
    if (blinn) {
        vec3 h = normalize(l + v);
        spec = pow(max(dot(n, h), 0.0), shininess);
    } else {
        vec3 r = reflect(-l, n);
        spec = pow(max(dot(v, r), 0.0), shininess * 0.25);
    }
    vec3 specular = vec3(0.3) * spec * lightColor;

    outColor = vec4(ambient + diffuse + specular, 1.0);
}
