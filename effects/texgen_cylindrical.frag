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
in vec3 modelPosition;      // read with PER_FRAGMENT only

uniform sampler2D diffuseMap;
uniform float height;        // length of the model along z that the image covers

out vec4 fragColor;

const float PI = 3.14159265358979;

void main()
{
    // Per vertex (the default): the mapping evaluated at the vertices, interpolated. With
    // PER_FRAGMENT, the same mapping from the interpolated model position: exact on the
    // triangles' own surface, at a few more instructions per fragment.
    vec2 st = uv;
    float stAlt = uAlt;
#ifdef PER_FRAGMENT
    float lon = atan(modelPosition.y, modelPosition.x) / (2.0 * PI) + 0.5;
    st = vec2(lon, modelPosition.z / height + 0.5);
    stAlt = fract(lon + 0.5) - 0.5;
#endif
    vec2 dx = dFdx(st);
    vec2 dy = dFdy(st);
    float dxAlt = dFdx(stAlt);
    float dyAlt = dFdy(stAlt);

    bool useAlt = abs(dxAlt) + abs(dyAlt) < abs(dx.x) + abs(dy.x);
    float u = useAlt ? stAlt : st.x;
    vec2 gx = vec2(useAlt ? dxAlt : dx.x, dx.y);
    vec2 gy = vec2(useAlt ? dyAlt : dy.x, dy.y);

    fragColor = vec4(textureGrad(diffuseMap, vec2(u, st.y), gx, gy).rgb, 1.0);
}
