// exercises: GLSL 1.10 struct declaration with nested struct members, struct constructors, whole-struct assignment (a copy, not an alias), struct == and != comparing every member (nested too), struct as function parameter and return value, member access chains a.inner.v.y
// pending: E0300 Can't resolve type: IncompatibleOperands("Equal(Struct ...)") (== and != on structs)
#version 110

uniform vec3 baseColor;
varying vec2 uv;

struct Inner {
    vec2 v;
    float w;
};

struct Material {
    vec3 color;
    Inner inner;
    bool lit;
};

Material tinted(Material m, float k)
{
    m.color *= k;            // the caller's copy is unchanged
    return m;
}

void main()
{
    Material a = Material(baseColor, Inner(uv, 0.5), true);
    Material b = a;          // copy
    b.inner.v.y += 0.25;
    Material c = tinted(a, 0.5);
    Material d = Material(baseColor, Inner(uv, 0.5), true);

    float same = (a == d) ? 1.0 : 0.0;       // equal member by member
    float diff = (a != b) ? 1.0 : 0.0;       // differ in inner.v.y
    float untouched = (a.color == baseColor) ? 1.0 : 0.0;

    vec3 col = c.color * 0.6 + vec3(b.inner.v * 0.5, a.inner.w * 0.5);
    col = mix(col, vec3(1.0, 0.0, 0.0), 1.0 - same * diff * untouched);
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
