// exercises: GLSL 1.30 structs and arrays: struct constructors assigned into a struct's array member, array constructors vec3[3](...) and float[3](...), .length() on arrays, arrays of structs, struct and array assignment, == and != on struct members and array elements, const arrays indexed by a loop counter and by a clamped int
#version 130

struct Stop {
    float at;
    vec3 color;
};

struct Ramp {
    Stop stops[4];
    float gain;
};

const vec3 palette[3] = vec3[3](vec3(0.9, 0.2, 0.1), vec3(0.2, 0.8, 0.3), vec3(0.1, 0.3, 0.9));

in vec2 uv;
out vec4 fragColor;

vec3 evaluate(Ramp r, float t)
{
    vec3 c = r.stops[0].color;
    for (int i = 1; i < r.stops.length(); i++) {
        float k = smoothstep(r.stops[i - 1].at, r.stops[i].at, t);
        c = mix(c, r.stops[i].color, k);
    }
    return c * r.gain;
}

void main()
{
    Ramp r;
    r.stops[0] = Stop(0.0, vec3(0.0, 0.0, 0.2));
    r.stops[1] = Stop(0.35, vec3(0.8, 0.1, 0.3));
    r.stops[2] = Stop(0.7, vec3(1.0, 0.8, 0.2));
    r.stops[3] = Stop(1.0, vec3(1.0));
    r.gain = 0.9;
    Ramp copy = r;
    copy.stops[2].color = palette[1];
    float weights[3] = float[3](0.5, 0.3, 0.2);
    float w2[3];
    w2 = weights;
    bool same = w2[1] == weights[1];
    bool changed = copy.stops[2].color != r.stops[2].color && copy.gain == r.gain;
    int idx = clamp(int(uv.y * 3.0), 0, palette.length() - 1);
    vec3 c = evaluate(uv.x < 0.5 ? r : copy, uv.x) * weights[0]
           + evaluate(copy, uv.y) * w2[1]
           + palette[idx] * weights[2];
    if (same && changed)
        c += 0.05;
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
