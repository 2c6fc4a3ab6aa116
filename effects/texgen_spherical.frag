#version 150
// ---------------------------------------------------------------------------
// texgen_spherical.frag -- sample the latitude/longitude image, choosing per
// triangle between u and uAlt so the longitude seam disappears.
//
// In a triangle that crosses u's seam, u sweeps almost all of [0, 1], so
// fwidth(u) = |du/dx| + |du/dy| is far larger than fwidth(uAlt); across
// uAlt's seam (longitude 0) it is the other way round; elsewhere the two
// differ only by the constant 0 or 1 and give the same texel under Repeat.
// So we take the one with the smaller screen-space rate of change.
//
// textureGrad() is given the derivatives of the chosen coordinate, because
// letting texture() differentiate the selected value would see the 0/1 jump
// where the choice flips between neighbouring pixels and pick the coarsest
// mip level there.  Derivatives are taken first, in uniform control flow.
// Near the poles u changes quickly even without a seam (the meridians
// converge), so the filtering there is legitimately coarse in u.
// ---------------------------------------------------------------------------

in vec2 uv;
in float uAlt;
in vec3 modelPosition;      // read with PER_FRAGMENT only

uniform sampler2D diffuseMap;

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
    float R = max(length(modelPosition), 1e-8);
    float lon = atan(modelPosition.y, modelPosition.x) / (2.0 * PI) + 0.5;
    st = vec2(lon, asin(clamp(modelPosition.z / R, -1.0, 1.0)) / PI + 0.5);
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
