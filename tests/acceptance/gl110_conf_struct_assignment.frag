// exercises: GLSL 1.10 struct declaration with nested struct members, struct constructors, whole-struct assignment (a copy, not an alias: changing the copy leaves the original), struct as function parameter (copied in) and return value, member access chains a.inner.v.y, members compared one by one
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
    m.inner.w = 0.9;
    return m;
}

void main()
{
    Material a = Material(baseColor, Inner(uv, 0.5), true);
    Material b = a;          // copy
    b.inner.v.y += 0.25;
    b.lit = false;
    Material c = tinted(a, 0.5);
    Inner in2 = c.inner;
    bool untouched = a.color == baseColor && a.inner.w == 0.5 && a.lit && a.inner.v.y == uv.y;

    vec3 col = c.color * 0.6 + vec3(b.inner.v * 0.5, in2.w * 0.3);
    col.b += b.lit ? 0.5 : 0.0;
    col = mix(col, vec3(1.0, 0.0, 1.0), untouched ? 0.0 : 1.0);
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
