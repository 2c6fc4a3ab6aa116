// exercises: GLSL 1.50 deferred shading light pass reading a G-buffer (position, normal, albedo+specular samplers) with texture(), a point light loop over a constant-sized uniform array with attenuation, a single colour output
#version 150

const int NR_LIGHTS = 4;

uniform sampler2D gPosition;
uniform sampler2D gNormal;
uniform sampler2D gAlbedoSpec;
uniform vec3 lightPositions[NR_LIGHTS];
uniform vec3 lightColors[NR_LIGHTS];
uniform vec3 viewPos;

in vec2 texCoords;
out vec4 fragColor;

void main()
{
    vec3 fragPos = texture(gPosition, texCoords).rgb;
    vec3 n = normalize(texture(gNormal, texCoords).rgb * 2.0 - 1.0 + vec3(0.0, 0.0, 1.5));
    vec4 as = texture(gAlbedoSpec, texCoords);
    vec3 lighting = as.rgb * 0.1;
    vec3 v = normalize(viewPos - fragPos + vec3(0.0, 0.0, 0.5));
    for (int i = 0; i < NR_LIGHTS; ++i) {
        vec3 d = lightPositions[i] - fragPos + vec3(0.0, 0.0, 0.7);
        float dist = length(d);
        vec3 l = d / dist;
        vec3 h = normalize(l + v);
        float att = 1.0 / (1.0 + 0.7 * dist + 1.8 * dist * dist);
        vec3 diffuse = max(dot(n, l), 0.0) * as.rgb * lightColors[i];
        vec3 specular = lightColors[i] * pow(max(dot(n, h), 0.0), 16.0) * as.a;
        lighting += (diffuse + specular) * att * 2.0;
    }
    fragColor = vec4(lighting, 1.0);
}
