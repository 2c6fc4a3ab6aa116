// exercises: #version 450 core struct constructors (a struct argument inside a struct constructor), nested structs, a vec3 array member assigned from an array constructor (vec3[3](...)), float array members set element by element, a sized array initialised from an unsized float[](...) constructor, .length() on arrays and on an array member, array and struct assignment, == on array elements and struct members, structs as function parameters and return values
#version 450 core
struct Ramp {
    vec3 colors[3];
    float stops[3];
};

struct Material {
    Ramp ramp;
    float gloss;
    vec2 tiling;
};

uniform sampler2D detailMap;
uniform float blend;

in vec2 vUv;
in vec3 vNormal;
layout(location = 0) out vec4 fragColor;

Ramp sunsetRamp()
{
    Ramp r;
    r.colors = vec3[3](vec3(0.1, 0.05, 0.3), vec3(0.9, 0.4, 0.2), vec3(1.0, 0.9, 0.6));
    r.stops[0] = 0.0;
    r.stops[1] = 0.5;
    r.stops[2] = 1.0;
    return r;
}

vec3 sampleRamp(Ramp r, float t)
{
    vec3 c = r.colors[0];
    for (int i = 1; i < r.stops.length(); ++i)
        c = mix(c, r.colors[i], smoothstep(r.stops[i - 1], r.stops[i], t));
    return c;
}

Material makeMaterial(float gloss)
{
    return Material(sunsetRamp(), gloss, vec2(2.0, 3.0));
}

void main()
{
    Material m = makeMaterial(blend * 16.0);
    Material copy = m;
    copy.ramp.colors[1] = vec3(0.2, 0.8, 0.4);
    float weights[3] = float[](0.25, 0.5, 0.25);
    float w[3] = weights;
    bool same = (w[1] == weights[1]) && (copy.gloss == m.gloss);

    float ndl = clamp(normalize(vNormal - 0.5 + vec3(0.0, 0.0, 0.6)).z, 0.0, 1.0);
    vec3 base = sampleRamp(m.ramp, ndl);
    vec3 other = sampleRamp(copy.ramp, vUv.x);
    vec3 detail = texture(detailMap, vUv * m.tiling).rgb;
    float spec = pow(ndl, m.gloss + 1.0);
    vec3 c = mix(base, other, w[1]) * (0.7 + 0.3 * detail) + spec * 0.2;
    fragColor = vec4(same ? c : vec3(1.0, 0.0, 1.0), float(weights.length()) / 3.0);
}
