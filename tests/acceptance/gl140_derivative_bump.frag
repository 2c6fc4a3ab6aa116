// exercises: GLSL 1.40 bump mapping without tangents from dFdx/dFdy of the position, the texture coordinate and a height texture read, all in uniform control flow (no W0030), uniform int debug switch after the derivatives
#version 140

uniform sampler2D heightMap;
uniform sampler2D diffuseMap;
uniform float bumpScale;
uniform int debugView;
uniform vec3 lightPos; // eye space

in vec3 eyePos;
in vec3 eyeNormal;
in vec2 texCoord;

out vec4 fragColor;

void main()
{
    vec3 dpdx = dFdx(eyePos);
    vec3 dpdy = dFdy(eyePos);
    float h = texture(heightMap, texCoord).r * bumpScale;
    float dhdx = dFdx(h);
    float dhdy = dFdy(h);

    vec3 n = normalize(eyeNormal);
    vec3 r1 = cross(dpdy, n);
    vec3 r2 = cross(n, dpdx);
    float det = dot(dpdx, r1);
    vec3 surfGrad = sign(det) * (dhdx * r1 + dhdy * r2);
    vec3 bumped = normalize(abs(det) * n - surfGrad);

    vec3 l = normalize(lightPos - eyePos);
    vec3 albedo = texture(diffuseMap, texCoord).rgb;
    vec3 color = albedo * (0.1 + max(dot(bumped, l), 0.0));
    if (debugView == 1)
        color = bumped * 0.5 + 0.5;
    else if (debugView == 2)
        color = vec3(fwidth(texCoord) * 64.0, 0.0);
    fragColor = vec4(color, 1.0);
}
