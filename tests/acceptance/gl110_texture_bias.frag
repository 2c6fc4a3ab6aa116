// exercises: GLSL 1.10 texture2D(sampler, coord, bias) and textureCube(sampler, dir, bias) with uniform LOD bias (implicit LOD in uniform control flow), texture2D without bias for comparison
#version 110

uniform sampler2D diffuseMap;
uniform samplerCube envMap;
uniform float lodBias;

varying vec2 uv;
varying vec3 dir;

void main()
{
    vec4 sharp = texture2D(diffuseMap, uv);
    vec4 soft = texture2D(diffuseMap, uv, lodBias * 2.0);
    vec3 d = dir * 2.0 - 1.0 + vec3(0.0, 0.0, 0.8);
    vec4 env = textureCube(envMap, d, lodBias);
    gl_FragColor = vec4(mix(sharp.rgb, soft.rgb, 0.5) * 0.7 + env.rgb * 0.3, 1.0);
}
