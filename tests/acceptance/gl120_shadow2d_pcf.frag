// exercises: GLSL 1.20 shadow mapping with sampler2DShadow, shadow2DProj on gl_TexCoord[1] and 3x3 PCF with shadow2D in a constant loop, gl_LightSource[0].diffuse, texture2D
#version 120

uniform sampler2D colorMap;
uniform sampler2DShadow shadowMap;
uniform float texelSize;

varying vec3 normal;
varying vec3 lightVec;

void main()
{
    vec4 shadowCoord = gl_TexCoord[1] / gl_TexCoord[1].q;
    float center = shadow2DProj(shadowMap, gl_TexCoord[1]).r;
    float sum = 0.0;
    for (int x = -1; x <= 1; x++) {
        for (int y = -1; y <= 1; y++) {
            vec3 offset = vec3(float(x), float(y), 0.0) * texelSize;
            sum += shadow2D(shadowMap, shadowCoord.xyz + offset).r;
        }
    }
    float lit = mix(center, sum / 9.0, 0.75);

    float ndotl = max(dot(normalize(normal), normalize(lightVec)), 0.0);
    vec4 base = texture2D(colorMap, gl_TexCoord[0].st);
    vec3 color = base.rgb * (0.25 + 0.75 * lit * ndotl) * gl_LightSource[0].diffuse.rgb;
    gl_FragColor = vec4(color, base.a);
}
