// exercises: GLSL 1.10 wrap lighting for a skin-like falloff: (N.L + w) / (1 + w) with a uniform wrap factor, a scatter tint near the terminator from smoothstep, a texture albedo
#version 110

uniform sampler2D skin;
uniform float wrap;
uniform vec3 scatterColor;

varying vec3 normal;
varying vec3 lightVec;
varying vec2 uv;

void main()
{
    vec3 n = normalize(normal - 0.5 + vec3(0.0, 0.0, 0.7));
    vec3 l = normalize(lightVec - 0.5 + vec3(0.0, 0.3, 0.5));
    float ndl = dot(n, l);
    float wrapped = max((ndl + wrap) / (1.0 + wrap), 0.0);
    float scatter = smoothstep(0.0, wrap + 0.01, wrapped) * (1.0 - smoothstep(wrap, wrap * 2.0 + 0.02, wrapped));
    vec3 albedo = texture2D(skin, uv).rgb;
    gl_FragColor = vec4(albedo * wrapped + scatterColor * scatter * 0.3, 1.0);
}
