// exercises: GLSL 1.30 omnidirectional shadow with samplerCubeShadow: texture(samplerCubeShadow, vec4(direction, depth)), depth from the dominant axis with a near/far projection, point light falloff
#version 130

uniform samplerCubeShadow shadowCube;
uniform vec3 lightPos;
uniform vec3 lightColor;
uniform vec2 nearFar;

in vec3 worldPos;
in vec3 worldNormal;

out vec4 fragColor;

float vectorToDepth(vec3 v)
{
    vec3 a = abs(v);
    float z = max(a.x, max(a.y, a.z));
    float n = nearFar.x;
    float f = nearFar.y;
    float ndc = (f + n) / (f - n) - (2.0 * f * n) / (f - n) / z;
    return ndc * 0.5 + 0.5;
}

void main()
{
    vec3 d = worldPos - lightPos;
    float lit = texture(shadowCube, vec4(d, vectorToDepth(d) - 0.0005));
    vec3 l = normalize(-d);
    float ndotl = max(dot(normalize(worldNormal), l), 0.0);
    float att = 1.0 / (1.0 + 0.05 * dot(d, d));
    fragColor = vec4(lightColor * ndotl * att * lit + vec3(0.03), 1.0);
}
