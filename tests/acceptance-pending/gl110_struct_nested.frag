// exercises: GLSL 1.10 structs: nested struct types, struct constructors, member access chains, struct assignment and copy semantics, == and != on structs, local arrays of structs, structs as function parameters and return values
// pending: E0300 == and != on struct values (GLSL 1.10 section 5.7): naga: Can't resolve type: IncompatibleOperands(NotEqual(Struct ...))
#version 110

struct Attenuation {
    float constant;
    float linear;
};

struct PointLight {
    vec3 position;
    vec3 color;
    Attenuation falloff;
};

struct Surface {
    vec3 albedo;
    float gloss;
};

uniform vec3 ambient;

varying vec3 position;
varying vec3 albedo;

vec3 shade(PointLight light, Surface s, vec3 p)
{
    float d = distance(light.position, p);
    float att = 1.0 / (light.falloff.constant + light.falloff.linear * d);
    return light.color * s.albedo * att * (0.5 + 0.5 * s.gloss);
}

Surface makeSurface(vec3 a)
{
    return Surface(a, a.g * 0.5 + 0.25);
}

void main()
{
    PointLight lights[2];
    lights[0] = PointLight(vec3(0.0, 0.0, 1.0), vec3(0.8, 0.6, 0.4), Attenuation(1.0, 0.5));
    lights[1] = lights[0];                        // a copy, changed below without touching [0]
    lights[1].position = vec3(1.0, 1.0, 0.5);
    lights[1].color = vec3(0.2, 0.4, 0.8);
    lights[1].falloff.linear = 1.5;

    Surface s = makeSurface(albedo);
    vec3 color = ambient * s.albedo * 0.3;
    for (int i = 0; i < 2; i++)
        color += shade(lights[i], s, position);

    if (lights[0] != lights[1] && lights[0].falloff == Attenuation(1.0, 0.5))
        color *= 0.85;
    gl_FragColor = vec4(clamp(color, 0.0, 1.0), 1.0);
}
