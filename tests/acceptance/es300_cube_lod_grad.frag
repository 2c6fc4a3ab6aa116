#version 300 es
// exercises: ESSL 3.00 samplerCube lookups: texture with bias, textureLod by roughness, textureGrad with vec3 derivatives, textureSize(samplerCube, lod) giving ivec2, reflection and refraction directions
precision mediump float;

uniform samplerCube u_env;
uniform float u_roughness;

in vec3 v_normal;
in vec3 v_viewDir;
in vec2 v_uv;
out vec4 o_color;

void main() {
    vec3 n = normalize(v_normal + vec3(v_uv - 0.5, 0.0) + vec3(0.0, 0.0, 1e-3));
    vec3 i = normalize(v_viewDir + vec3(0.0, 0.0, -1.0));
    vec3 r = reflect(i, n);
    vec3 t = refract(i, n, 0.75);
    ivec2 size = textureSize(u_env, 0);
    float maxLod = log2(float(max(size.x, 1)));
    vec3 sharp = texture(u_env, r, 0.0).rgb;
    vec3 rough = textureLod(u_env, r, u_roughness * maxLod).rgb;
    vec3 grad = textureGrad(u_env, t, vec3(0.02, 0.0, 0.0), vec3(0.0, 0.02, 0.0)).rgb;
    o_color = vec4(mix(mix(sharp, rough, 0.5), grad, 0.35), 1.0);
}
