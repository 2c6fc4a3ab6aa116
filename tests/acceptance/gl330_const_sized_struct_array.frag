// exercises: uniform arrays of structs sized by const int expressions, nested structs with vec3 and float members (std140 padding), a float array sized N * 2 + 1
#version 330 core
const int N = 3;
const int TAPS = N * 2 + 1;
struct Attenuation {
    float constant;
    vec3 coefficients;
};
struct PointLight {
    vec3 position;
    Attenuation attenuation;
    vec2 cone;
    vec3 color;
};
uniform PointLight lights[N];
uniform float weights[TAPS];
uniform vec3 ambient;
in vec3 vPosition;
in vec3 vNormal;
out vec4 fragColor;
void main() {
    vec3 n = normalize(vNormal);
    vec3 c = ambient;
    for (int i = 0; i < N; i++) {
        vec3 d = lights[i].position - vPosition;
        float dist = length(d);
        vec3 k = lights[i].attenuation.coefficients;
        float att = 1.0 / (lights[i].attenuation.constant + k.x * dist + k.y * dist * dist);
        c += max(dot(n, d / dist), 0.0) * att * lights[i].color * weights[i] * lights[i].cone.x;
    }
    fragColor = vec4(c, 1.0);
}
