#version 150
// ---------------------------------------------------------------------------
// bump_map.frag -- perturb the normal by the height map's slope, then light.
//
// From heights to a normal
//   Treat the height map as a height field over the (u, v) plane, in units
//   of texels:  z = bumpScale * h(u, v).  The normal of a height field
//   z = f(x, y) is (-df/dx, -df/dy, 1) (normalised), because the surface's
//   two slope vectors (1, 0, fx) and (0, 1, fy) have exactly that cross
//   product.  The slopes are estimated with central differences one texel
//   to each side,
//       dh/du ~ (h(u + du) - h(u - du)) / 2      du = 1 / textureSize.x
//       dh/dv ~ (h(v + dv) - h(v - dv)) / 2      dv = 1 / textureSize.y
//   so bumpScale is "height units per texel": larger means deeper relief.
//   textureSize(heightMap, 0) gives the size of the base level, so no
//   separate texelSize uniform is needed.
//
// Mipmapping note: when the map is minified the lookups come from a coarser
// mip level, where a one-base-texel step differs less; the bumps therefore
// fade with distance instead of sparkling -- a welcome side effect.
//
// From tangent space to world space
//   n_world = normalize(T * n.x + B * n.y + N * n.z), with the frame
//   re-orthonormalised here (Gram-Schmidt: T minus its component along N),
//   because interpolation leaves it neither unit length nor orthogonal.
//
// Lighting: Lambert diffuse from one point light plus a small ambient term;
// the base colour comes from diffuseMap.
// ---------------------------------------------------------------------------

in vec2 uv;
in vec3 worldPosition;
in vec3 worldNormal;
in vec4 worldTangent;

uniform sampler2D diffuseMap;
uniform sampler2D heightMap;        // red channel = height in [0, 1]
uniform float bumpScale;            // height units per texel
uniform vec3 lightPosition0;        // world space
uniform vec3 lightColor0;

out vec4 fragColor;

const float ambient = 0.05;

void main()
{
    // --- tangent-space normal from the height map -----------------------
    vec2 texel = 1.0 / vec2(textureSize(heightMap, 0));
    float hL = texture(heightMap, uv - vec2(texel.x, 0.0)).r;
    float hR = texture(heightMap, uv + vec2(texel.x, 0.0)).r;
    float hD = texture(heightMap, uv - vec2(0.0, texel.y)).r;
    float hU = texture(heightMap, uv + vec2(0.0, texel.y)).r;
    float dhdu = 0.5 * (hR - hL);
    float dhdv = 0.5 * (hU - hD);
    vec3 nTangent = normalize(vec3(-bumpScale * dhdu, -bumpScale * dhdv, 1.0));

    // --- orthonormal TBN frame in world space ---------------------------
    vec3 N = normalize(worldNormal);
    vec3 T = normalize(worldTangent.xyz - N * dot(N, worldTangent.xyz));
    vec3 B = cross(N, T) * worldTangent.w;
    vec3 n = normalize(mat3(T, B, N) * nTangent);

    // --- Lambert lighting -------------------------------------------------
    vec3 L = normalize(lightPosition0 - worldPosition);
    vec3 albedo = texture(diffuseMap, uv).rgb;
    vec3 colour = ambient * albedo + albedo * lightColor0 * max(dot(n, L), 0.0);
    fragColor = vec4(colour, 1.0);
}
