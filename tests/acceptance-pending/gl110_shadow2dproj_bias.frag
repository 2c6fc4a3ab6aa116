// exercises: GLSL 1.10 sampler2DShadow lookups with the optional bias argument: shadow2DProj(sampler, vec4, bias) and shadow2D(sampler, vec3, bias), beside the plain forms and a 2x2 PCF
// pending: E0300 shadow2D/shadow2DProj with a bias argument become texture/textureProj(sampler2DShadow, ..., bias), which naga does not know (Unknown function 'textureProj'); WebGPU's textureSampleCompare has no bias
#version 110

uniform sampler2DShadow shadowMap;
uniform vec2 texel;

varying vec4 shadowCoord;
varying vec3 color;

void main()
{
    vec4 sc = vec4(shadowCoord.xy, shadowCoord.z - 0.05, 1.0 + 0.2 * shadowCoord.w);
    float lit = shadow2DProj(shadowMap, sc).r;
    float biased = shadow2DProj(shadowMap, sc, 0.5).r * 0.5 + shadow2D(shadowMap, sc.xyz / sc.w, 0.5).r * 0.5;
    vec3 p = sc.xyz / sc.w;
    float pcf = 0.0;
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++)
            pcf += shadow2D(shadowMap, p + vec3(vec2(float(i), float(j)) * texel * 0.01, 0.0)).r;
    float visibility = 0.3 + 0.25 * lit + 0.25 * pcf * 0.25 + 0.2 * biased;
    gl_FragColor = vec4(color * visibility, 1.0);
}
