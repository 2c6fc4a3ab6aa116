// exercises: GLSL 1.30 samplers as function parameters (sampler2D, samplerCube and sampler2DShadow passed to helpers), overloads differing only in the sampler type, the same helper called with two different sampler uniforms
#version 130

uniform sampler2D baseMap;
uniform sampler2D overlayMap;
uniform samplerCube envMap;
uniform sampler2DShadow shadowMap;

in vec2 uv;
in vec3 dir;
out vec4 fragColor;

vec3 fetch(sampler2D s, vec2 p) { return texture(s, p).rgb; }
vec3 fetch(samplerCube s, vec3 d) { return texture(s, d).rgb; }
float shadowed(sampler2DShadow s, vec2 p, float depth) { return texture(s, vec3(p, depth)); }

void main()
{
    vec3 d = dir * 2.0 - 1.0 + vec3(0.0, 0.0, 1.3);
    vec3 c = fetch(baseMap, uv) * 0.6 + fetch(overlayMap, uv.yx) * 0.2 + fetch(envMap, d) * 0.2;
    c *= 0.5 + 0.5 * shadowed(shadowMap, uv, 0.3 + 0.4 * uv.x);
    fragColor = vec4(c, 1.0);
}
