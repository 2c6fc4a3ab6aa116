#version 150
// ---------------------------------------------------------------------------
// bump_map.vert -- bump mapping from a height map, in tangent space.
//
// What it shows
//   Fine relief (bricks, rivets, orange peel) without extra geometry: only
//   the NORMAL used for lighting is changed, per pixel, according to the
//   slope of a height map.  The silhouette stays flat; the shading does not.
//
// Tangent space
//   The height map's slopes are measured along the texture axes u and v, so
//   the perturbed normal is naturally expressed in the frame
//       T = direction of increasing u on the surface   (tangent.xyz)
//       B = direction of increasing v                  (bitangent)
//       N = surface normal
//   Only T and N are stored per vertex; B = cross(N, T) * tangent.w, where
//   tangent.w = +1 or -1 records the handedness of the (u, v) layout --
//   mirrored UVs (a texture flipped on one half of a symmetric model) have
//   w = -1, and without it their bumps would light up inside out.
//
// Transforming the frame to world space
//   T is a direction ALONG the surface, so it transforms with modelToWorld's
//   3x3 part; N is perpendicular to the surface, so it transforms with the
//   inverse transpose of that part (the two agree for rotations and uniform
//   scale, and differ under non-uniform scale).  A mirroring modelToWorld
//   (negative determinant) flips the handedness once more, so w is
//   multiplied by the determinant's sign.
//   The fragment stage re-orthonormalises the interpolated frame.
// ---------------------------------------------------------------------------

in vec3 position;
in vec3 normal;
in vec2 texcoord;
in vec4 tangent;            // xyz = tangent along +u, w = handedness (+1 / -1)

uniform mat4 modelToWorld;
uniform mat4 worldToView;
uniform mat4 viewToClip;

out vec2 uv;
out vec3 worldPosition;
out vec3 worldNormal;
out vec4 worldTangent;      // xyz = world tangent, w = handedness

void main()
{
    vec4 wp = modelToWorld * vec4(position, 1.0);
    mat3 m = mat3(modelToWorld);

    uv = texcoord;
    worldPosition = wp.xyz;
    worldNormal = transpose(inverse(m)) * normal;
    float mirror = determinant(m) < 0.0 ? -1.0 : 1.0;
    worldTangent = vec4(m * tangent.xyz, tangent.w * mirror);

    gl_Position = viewToClip * worldToView * wp;
}
