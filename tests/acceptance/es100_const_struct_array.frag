// exercises: ES 1.00 uniform array of structs sized by a const int expression (MAX_LIGHTS * 2), a uniform int count compared in a constant-bounded loop, struct with vec3 and float members
#version 100
precision mediump float;

const int MAX_LIGHTS = 2;
const int MAX_TOTAL = MAX_LIGHTS * 2;

struct PointLight {
    vec3 position;
    vec3 color;
    float intensity;
};

uniform PointLight u_lights[MAX_TOTAL];
uniform int u_count;
uniform vec3 u_ambient;

varying vec3 v_position;
varying vec3 v_normal;

void main()
{
    vec3 n = normalize(v_normal);
    vec3 c = u_ambient;
    for (int i = 0; i < MAX_TOTAL; i++) {
        if (i >= u_count)
            break;
        vec3 d = u_lights[i].position - v_position;
        float att = u_lights[i].intensity / (1.0 + dot(d, d));
        c += u_lights[i].color * max(dot(n, normalize(d)), 0.0) * att;
    }
    gl_FragColor = vec4(c, 1.0);
}
