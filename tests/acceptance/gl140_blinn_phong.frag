// exercises: GLSL 1.40 Blinn-Phong fragment stage with a gloss map in the alpha channel, out vec4, texture(), pow with a uniform exponent
#version 140

uniform sampler2D diffuseGloss;
uniform vec3 lightColor;
uniform float shininess;

in vec3 N;
in vec3 L;
in vec3 H;
in vec2 uv;

out vec4 fragColor;

void main()
{
    vec3 n = normalize(N);
    vec4 tex = texture(diffuseGloss, uv);
    float diff = max(dot(n, normalize(L)), 0.0);
    float spec = pow(max(dot(n, normalize(H)), 0.0), shininess) * tex.a;
    fragColor = vec4(tex.rgb * (0.1 + diff) * lightColor + spec * lightColor, 1.0);
}
