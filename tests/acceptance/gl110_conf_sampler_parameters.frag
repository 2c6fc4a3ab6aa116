// exercises: GLSL 1.10 samplers as function parameters (sampler2D and samplerCube as in parameters), a sampler passed through two levels of calls, the same helper called with two different samplers, lookups inside the helpers in uniform control flow
#version 110

uniform sampler2D diffuseMap;
uniform sampler2D detailMap;
uniform samplerCube envMap;
varying vec2 uv;

vec3 fetch(sampler2D s, vec2 p)
{
    return texture2D(s, p).rgb;
}

vec3 layered(sampler2D base, sampler2D detail, vec2 p)
{
    return fetch(base, p) * (0.5 + fetch(detail, p * 3.0));
}

vec3 reflection(samplerCube c, vec3 d)
{
    return textureCube(c, d).rgb;
}

void main()
{
    vec3 col = layered(diffuseMap, detailMap, uv) * 0.6;
    col += reflection(envMap, normalize(vec3(uv - 0.5, 1.0))) * 0.3;
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
