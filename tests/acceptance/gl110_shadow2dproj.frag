// exercises: GLSL 1.10 sampler2DShadow with shadow2DProj (the coordinate divided by .w before the depth compare) and shadow2D, a depth bias, a 2x2 constant-offset PCF in a constant loop
#version 110

uniform sampler2DShadow shadowMap;
uniform vec2 texel;

varying vec4 shadowCoord;
varying vec3 color;

void main()
{
    vec4 sc = vec4(shadowCoord.xy, shadowCoord.z - 0.05, 1.0 + 0.2 * shadowCoord.w);
    float lit = shadow2DProj(shadowMap, sc).r;
    vec3 p = sc.xyz / sc.w;
    float pcf = 0.0;
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++)
            pcf += shadow2D(shadowMap, p + vec3(vec2(float(i), float(j)) * texel * 0.01, 0.0)).r;
    float visibility = 0.3 + 0.35 * lit + 0.35 * pcf * 0.25;
    gl_FragColor = vec4(color * visibility, 1.0);
}
