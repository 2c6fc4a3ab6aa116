// exercises: GLSL 1.20 fragment globals with non-constant initializers from varyings and uniforms (vec2 uv = texCoord, vec3 n = normalize(vNormal)), a const array initialiser, texture2D
#version 120

uniform sampler2D diffuseMap;
uniform vec3 lightDir;
uniform float tiling;

varying vec2 texCoord;
varying vec3 vNormal;

vec2 uv = texCoord * tiling;
vec3 n = normalize(vNormal);
float ndotl = max(dot(n, normalize(lightDir)), 0.0);
const vec3 bands[3] = vec3[3](vec3(0.3), vec3(0.6), vec3(1.0));

void main()
{
    int band = int(min(ndotl * 3.0, 2.0));
    vec4 base = texture2D(diffuseMap, uv);
    gl_FragColor = vec4(base.rgb * bands[band], base.a);
}
