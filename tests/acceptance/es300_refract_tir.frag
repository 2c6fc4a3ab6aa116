#version 300 es
// exercises: ESSL 3.00 refract() including total internal reflection (eta > 1 at grazing angles returns vec3(0)), reflect on the same inputs, a glass-to-air interface shown as mixed refracted/reflected cube-map colours with textureLod
precision highp float;

uniform samplerCube u_env;
uniform float u_eta;

in vec2 v_uv;
out vec4 o_color;

void main() {
    vec2 p = v_uv * 2.0 - 1.0;
    vec3 i = normalize(vec3(p * 1.5, -1.0));
    vec3 n = vec3(0.0, 0.0, 1.0);
    float eta = 1.3 + 0.4 * u_eta;                  // glass to air
    vec3 t = refract(i, n, eta);                    // zero where total internal reflection happens
    vec3 r = reflect(i, n);
    float tir = 1.0 - step(1e-6, dot(t, t));
    vec3 refr = textureLod(u_env, t + vec3(0.0, 0.0, -1e-3), 0.0).rgb;
    vec3 refl = textureLod(u_env, r, 0.0).rgb;
    float k = 1.0 - eta * eta * (1.0 - dot(n, i) * dot(n, i));
    vec3 c = mix(refr, refl, tir);
    c = mix(c, vec3(clamp(k * 0.5 + 0.5, 0.0, 1.0)), 0.2);
    o_color = vec4(c, 1.0);
}
