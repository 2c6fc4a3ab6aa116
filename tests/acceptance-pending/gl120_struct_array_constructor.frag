// exercises: GLSL 1.20 const arrays of structs built with an array constructor of struct constructors (Light[3](Light(...), ...)), .length() on them, a struct holding an array member, nested member and index chains (scene.lights[i].color)
// pending: E0301 a struct with vec3 members built in a const global or inside an array constructor (Light[3](Light(...), ...)) misses effectc's padding member: naga: Composing expects 3 components but 2 were given (a local `Light k = Light(...)` is padded and passes)
#version 120

struct Light {
    vec3 direction;
    vec3 color;
};

struct Rig {
    Light lights[3];
    float exposure;
};

const Light KEY_FILL_RIM[3] = Light[3](
    Light(vec3(0.5, 0.7, 1.0), vec3(0.9, 0.8, 0.7)),
    Light(vec3(-0.6, 0.2, 1.0), vec3(0.2, 0.3, 0.5)),
    Light(vec3(0.0, -0.8, -0.4), vec3(0.6, 0.6, 0.6)));

uniform sampler2D albedoMap;

varying vec3 normal;
varying vec2 uv;

void main()
{
    Rig rig;
    rig.lights = KEY_FILL_RIM;
    rig.exposure = 0.8;
    vec3 n = normalize(normal - 0.5 + vec3(0.0, 0.0, 0.8));
    vec3 albedo = texture2D(albedoMap, uv).rgb;
    vec3 c = vec3(0.05);
    for (int i = 0; i < KEY_FILL_RIM.length(); i++)
        c += rig.lights[i].color * max(dot(n, normalize(rig.lights[i].direction)), 0.0);
    gl_FragColor = vec4(clamp(albedo * c * rig.exposure, 0.0, 1.0), 1.0);
}
