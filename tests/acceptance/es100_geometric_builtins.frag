// exercises: ES 1.00 geometric built-ins: length, distance, dot, cross, normalize, faceforward, reflect, refract (vec2/vec3 overloads), environment reflection and refraction with textureCube
#version 100
precision mediump float;

uniform samplerCube u_env;
uniform vec3 u_lightPos;
uniform float u_eta;

varying vec3 v_normal;
varying vec3 v_position;
varying vec2 v_uv;

void main()
{
    vec3 n = normalize(v_normal + vec3(0.0, 0.0, 0.001));
    vec3 eye = vec3(0.0, 0.0, 3.0);
    vec3 i = normalize(v_position - eye);
    vec3 nf = faceforward(n, i, n);
    vec3 r = reflect(i, nf);
    vec3 t = refract(i, nf, 0.5 + 0.3 * u_eta);
    vec3 tangent = normalize(cross(nf, vec3(0.0, 1.0, 0.001)));
    float d = distance(v_position, u_lightPos);
    float len = length(v_uv - 0.5);
    vec2 r2 = reflect(normalize(v_uv - vec2(0.3, 0.7)), vec2(0.0, 1.0));
    float diffuse = max(dot(nf, normalize(u_lightPos - v_position)), 0.0);
    vec3 env = mix(textureCube(u_env, r).rgb, textureCube(u_env, t).rgb, 0.5);
    vec3 c = env * (0.4 + 0.6 * diffuse) / (1.0 + 0.1 * d);
    c += 0.1 * abs(tangent) + vec3(0.2 * len) + 0.05 * vec3(r2, 0.0);
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
