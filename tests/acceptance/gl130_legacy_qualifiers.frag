// exercises: GLSL 1.30 deprecated-but-legal fragment forms: `varying` inputs, a 1.30 `in` beside them, texture2D() (deprecated name, still available in 1.30) next to texture(), gl_FragColor output
#version 130

uniform sampler2D diffuseMap;
uniform sampler2D detailMap;

varying vec3 vNormal;
varying vec2 vUV;
in float vHeight;

void main()
{
    vec3 n = normalize(vNormal - 0.5 + vec3(0.0, 0.0, 1.0));
    float d = max(dot(n, normalize(vec3(0.3, 0.5, 0.8))), 0.0);
    vec3 base = texture2D(diffuseMap, vUV).rgb;
    vec3 detail = texture(detailMap, vUV * 4.0).rgb;
    gl_FragColor = vec4(base * (detail * 0.5 + 0.5) * (0.2 + 0.8 * d) + 0.1 * vHeight, 1.0);
}
