#version 150
// ---------------------------------------------------------------------------
// texgen_cylindrical.frag -- sample with whichever of u / uAlt has no seam.
//
// In a triangle crossing the seam of u, u sweeps nearly the whole [0, 1]
// range, so its screen-space rate of change fwidth(u) = |du/dx| + |du/dy| is
// huge, while uAlt changes smoothly (and the other way round at angle 0).
// Everywhere else the two differ by a constant (0 or 1) and have the same
// derivatives, so either will do.  Choosing the one with the smaller
// fwidth therefore removes the seam.  Derivatives are constant-ish over a
// triangle, so the choice is made consistently for a whole triangle.
//
// Mip selection: texture() would differentiate the *selected* value, which
// can jump by 1 between neighbouring pixels where the choice flips; we use
// textureGrad() with the derivatives of the chosen coordinate instead.
// All derivatives are computed before any selection, in uniform control
// flow, as GLSL requires for dFdx/dFdy to be defined.
// ---------------------------------------------------------------------------

in vec2 uv;
in float uAlt;

uniform sampler2D diffuseMap;

out vec4 fragColor;

void main()
{
    vec2 dx = dFdx(uv);
    vec2 dy = dFdy(uv);
    float dxAlt = dFdx(uAlt);
    float dyAlt = dFdy(uAlt);

    bool useAlt = abs(dxAlt) + abs(dyAlt) < abs(dx.x) + abs(dy.x);
    float u = useAlt ? uAlt : uv.x;
    vec2 gx = vec2(useAlt ? dxAlt : dx.x, dx.y);
    vec2 gy = vec2(useAlt ? dyAlt : dy.x, dy.y);

    fragColor = vec4(textureGrad(diffuseMap, vec2(u, uv.y), gx, gy).rgb, 1.0);
}
