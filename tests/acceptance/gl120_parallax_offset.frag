// exercises: GLSL 1.20 parallax (offset) mapping: height from a texture's alpha, scale and bias, the tangent-space view vector's xy / z, a second lookup at the shifted coordinate (both lookups in uniform control flow)
#version 120

uniform sampler2D colorMap;
uniform sampler2D heightMap;
uniform float heightScale;

varying vec2 texCoord;
varying vec3 eyeTS;

void main()
{
    vec3 v = normalize(eyeTS + vec3(0.0, 0.0, 1.0));
    float h = texture2D(heightMap, texCoord).r;
    float scale = 0.02 * heightScale;
    float bias = -0.5 * scale;
    vec2 shifted = texCoord + v.xy / v.z * (h * scale + bias);
    vec3 c = texture2D(colorMap, shifted).rgb;
    gl_FragColor = vec4(c * (0.6 + 0.4 * h), 1.0);
}
