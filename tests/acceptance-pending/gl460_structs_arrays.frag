// exercises: #version 460 core struct constructors, nested structs, arrays of structs with array constructors (Type[N](...)), unsized-initialised arrays (float[]), .length() on arrays and on an array member, array and struct assignment, == on structs and arrays, structs as function parameters and return values
// pending: E0300 == on structs and on whole arrays: Can't resolve type: IncompatibleOperands("Equal(Struct { ... })") and IncompatibleOperands("Equal(Array { ... })"); a struct constructor taking array constructors, `Ramp(vec3[3](...), float[3](...))`, also fails validation (global const or local) (E0301 Composing 1's component type is not expected); a float[3] constructor stored into a struct's float array member fails too (E0301 The type of [7] doesn't match the type stored in [3]); an implicitly sized local `float weights[] = float[](...)` fails (E0301 Local variable has a type that can't be stored in a local variable)
#version 460 core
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

const Ramp sunset = Ramp(vec3[3](vec3(0.1, 0.05, 0.3), vec3(0.9, 0.4, 0.2), vec3(1.0, 0.9, 0.6)),
                         float[3](0.0, 0.5, 1.0));

vec3 sampleRamp(Ramp r, float t)
{
    vec3 c = r.colors[0];
    for (int i = 1; i < r.stops.length(); ++i)
        c = mix(c, r.colors[i], smoothstep(r.stops[i - 1], r.stops[i], t));
    return c;
}

Material makeMaterial(float gloss)
{
    return Material(sunset, gloss, vec2(2.0, 3.0));
}

void main()
{
    Material m = makeMaterial(blend * 16.0);
    Material copy = m;
    copy.ramp.colors[1] = vec3(0.2, 0.8, 0.4);
    float weights[] = float[](0.25, 0.5, 0.25);
    float w[3] = weights;
    bool same = (m.ramp == sunset) && (w == weights) && !(copy.ramp == m.ramp);

    float ndl = clamp(normalize(vNormal - 0.5 + vec3(0.0, 0.0, 0.6)).z, 0.0, 1.0);
    vec3 base = sampleRamp(m.ramp, ndl);
    vec3 other = sampleRamp(copy.ramp, vUv.x);
    vec3 detail = texture(detailMap, vUv * m.tiling).rgb;
    float spec = pow(ndl, m.gloss + 1.0);
    vec3 c = mix(base, other, w[1]) * (0.7 + 0.3 * detail) + spec * 0.2;
    fragColor = vec4(same ? c : vec3(1.0, 0.0, 1.0), float(weights.length()) / 3.0);
}
