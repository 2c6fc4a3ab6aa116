// exercises: GLSL 1.30 arrays of structs filled element by element with struct constructors, indexing then member access (lights[i].dir), writing one member of one element, structs containing arrays (Ramp.stops[4]) filled element by element, nested indexing ramp.stops[i].y, a struct array passed to and modified through an inout parameter
#version 130

uniform vec3 ambient;
in vec3 normalVec;
in vec2 uv;
out vec4 fragColor;

struct Light {
    vec3 dir;
    vec3 color;
};

struct Ramp {
    vec2 stops[4];
};

void dim(inout Light l[3], float k)
{
    for (int i = 0; i < 3; i++)
        l[i].color *= k;
}

void main()
{
    Light lights[3];
    lights[0] = Light(vec3(0.0, 0.0, 1.0), vec3(0.8, 0.4, 0.2));
    lights[1] = Light(vec3(0.6, 0.0, 0.8), vec3(0.2, 0.6, 0.3));
    lights[2] = Light(vec3(0.0, 0.6, 0.8), vec3(0.1, 0.3, 0.7));
    lights[2].color.r = uv.x;
    dim(lights, 0.9);
    Ramp ramp;
    ramp.stops[0] = vec2(0.0, 0.1);
    ramp.stops[1] = vec2(0.3, 0.4);
    ramp.stops[2] = vec2(0.6, 0.7);
    ramp.stops[3] = vec2(1.0, 1.0);

    vec3 n = normalize(normalVec * 2.0 - 1.0 + vec3(0.0, 0.0, 1.5));
    vec3 c = ambient * 0.2;
    for (int i = 0; i < 3; i++) {
        float d = max(dot(n, lights[i].dir), 0.0);
        float r = ramp.stops[0].y;
        for (int s = 1; s < 4; s++)
            r = mix(r, ramp.stops[s].y, smoothstep(ramp.stops[s - 1].x, ramp.stops[s].x, d));
        c += lights[i].color * r;
    }
    fragColor = vec4(clamp(c * 0.7, 0.0, 1.0), 1.0);
}
