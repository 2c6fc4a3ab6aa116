// exercises: GLSL 1.50 input interface block matched by block name (`in Vertex {...} fin;` with a different instance name), members with interpolation qualifiers, array member indexed by constants, two textures blended
#version 150

uniform sampler2D baseMap;
uniform sampler2D detailMap;
uniform vec3 lightPos;

in Vertex {
    vec3 worldPos;
    vec3 normal;
    vec2 uv[2];
    flat float shade;
    noperspective vec2 screen;
} fin;

out vec4 fragColor;

void main()
{
    vec3 n = normalize(fin.normal);
    vec3 l = normalize(lightPos - fin.worldPos);
    float d = max(dot(n, l), 0.0);
    vec3 base = texture(baseMap, fin.uv[0]).rgb;
    vec3 detail = texture(detailMap, fin.uv[1]).rgb;
    vec3 c = base * mix(vec3(1.0), detail * 2.0, 0.3) * (0.2 + 0.8 * d) * fin.shade;
    c *= 0.8 + 0.2 * smoothstep(0.0, 0.7, fin.screen.x);
    fragColor = vec4(c, 1.0);
}
