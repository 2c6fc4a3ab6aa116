// exercises: GLSL 1.10 sampler1DShadow with shadow1D and shadow1DProj, sampler2DShadow with shadow2D and shadow2DProj bias overloads, texture2DProj(sampler2D, vec4, bias)
// pending: E0206 `sampler1DShadow` is not supported: effects sample sampler2D and samplerCube
#version 110

uniform sampler1DShadow depthRow;
uniform sampler2DShadow shadowMap;
uniform sampler2D projector;

varying vec4 shadowCoord;

void main()
{
    float a = shadow1D(depthRow, vec3(shadowCoord.x, 0.0, 0.5)).r;
    float b = shadow1DProj(depthRow, vec4(shadowCoord.x, 0.0, 0.5, 1.0)).r;
    float c = shadow2D(shadowMap, vec3(shadowCoord.xy, 0.5), 0.5).r;
    float d = shadow2DProj(shadowMap, vec4(shadowCoord.xy, 0.5, 1.0), 0.5).r;
    vec3 p = texture2DProj(projector, vec4(shadowCoord.xy, 0.0, 1.0), 0.5).rgb;
    gl_FragColor = vec4(p * (0.4 + 0.15 * (a + b + c + d)), 1.0);
}
