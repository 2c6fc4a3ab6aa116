// exercises: GLSL 1.20 a struct holding an array of structs (Rig.lights[3]), elements filled with struct constructors, .length() on the member array, nested member and index chains (rig.lights[i].color), a struct passed to a function
#version 120

struct Light {
    vec3 direction;
    vec3 color;
};

struct Rig {
    Light lights[3];
    float exposure;
};

uniform sampler2D albedoMap;

varying vec3 normal;
varying vec2 uv;

vec3 lightRig(Rig rig, vec3 n)
{
    vec3 c = vec3(0.05);
    for (int i = 0; i < rig.lights.length(); i++)
        c += rig.lights[i].color * max(dot(n, normalize(rig.lights[i].direction)), 0.0);
    return c * rig.exposure;
}

void main()
{
    Rig rig;
    rig.lights[0] = Light(vec3(0.5, 0.7, 1.0), vec3(0.9, 0.8, 0.7));     // key
    rig.lights[1] = Light(vec3(-0.6, 0.2, 1.0), vec3(0.2, 0.3, 0.5));    // fill
    rig.lights[2] = Light(vec3(0.0, -0.8, -0.4), vec3(0.6, 0.6, 0.6));   // rim
    rig.exposure = 0.8;
    vec3 n = normalize(normal - 0.5 + vec3(0.0, 0.0, 0.8));
    vec3 albedo = texture2D(albedoMap, uv).rgb;
    gl_FragColor = vec4(clamp(albedo * lightRig(rig, n), 0.0, 1.0), 1.0);
}
