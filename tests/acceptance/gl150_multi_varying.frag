// exercises: #version 150, several loose in varyings, detail-texture multitexturing, eye-space headlight
#version 150

uniform sampler2D baseMap;
uniform sampler2D detailMap;
uniform float detailStrength;

in vec3 eyePosition;
in vec3 eyeNormal;
in vec4 vertColor;
in vec2 uv0;
in vec2 uv1;

out vec4 outColor;

void main()
{
    vec3 n = normalize(eyeNormal);
    vec3 l = normalize(-eyePosition); // headlight
    float ndotl = max(dot(n, l), 0.0);

    vec4 base = texture(baseMap, uv0) * vertColor;
    vec3 detail = texture(detailMap, uv1).rgb * 2.0;
    vec3 c = base.rgb * mix(vec3(1.0), detail, detailStrength) * ndotl;

    outColor = vec4(c, base.a);
}
