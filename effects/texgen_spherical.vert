#version 150
// ---------------------------------------------------------------------------
// texgen_spherical.vert -- spherical (latitude/longitude) texture-coordinate
// generation.
//
// What it shows
//   An equirectangular image (a world map) wrapped onto the model as if
//   projected from its centre, z being the polar axis:
//       R = |position|
//       u = atan(y, x) / (2*pi) + 0.5                 longitude -> [0, 1]
//       v = asin(clamp(z / R, -1, 1)) / pi + 0.5      latitude  -> [0, 1]
//   asin(z / R) is the latitude in [-pi/2, pi/2]; dividing by pi and adding
//   0.5 maps the south pole to v = 0 and the north pole to v = 1.
//
// Numerical guards
//   * R = 0 (a vertex at the centre) would divide by zero: R is clamped to
//     max(R, 1e-8); such a vertex has no direction anyway.
//   * clamp(z / R, -1, 1): at a pole |z| = R mathematically, but the rounded
//     length() can come out slightly smaller than |z|, giving z / R = 1 + eps,
//     and asin of anything outside [-1, 1] is undefined (NaN on most GPUs).
//
// The poles
//   At a pole vertex x = y = 0 and atan(0, 0) has no meaningful value (the
//   GLSL spec leaves it undefined; in practice it returns 0, so u = 0.5).
//   The pole is a genuine singularity of the mapping: the whole top row of
//   the image collapses to one point.  The triangles of the fan around it
//   interpolate u from 0.5 at the pole to each ring vertex's true u, so the
//   texture near the pole is sheared and pinched.  With coordinates generated
//   from the position nothing per vertex can fix this; keep pole regions of
//   the image plain, or tessellate finely there.
//
// The seam (longitude +-pi)
//   As in texgen_cylindrical, u jumps from 1 to 0 across the -x half-plane.
//   Duplicating the seam vertices (which the runtime does) cannot help
//   generated coordinates -- both copies have the same position and so the
//   same u -- so we also pass uAlt = fract(u + 0.5) - 0.5, which equals u
//   modulo 1 but has its jump at longitude 0; the fragment stage uses
//   whichever of the two varies less across the triangle (Tarini 2011).
// ---------------------------------------------------------------------------

in vec3 position;

uniform mat4 modelToWorld;
uniform mat4 worldToView;
uniform mat4 viewToClip;

out vec2 uv;                 // (u, v), seam at longitude +-pi
out float uAlt;              // u with its seam moved to longitude 0
out vec3 modelPosition;      // the position, for the PER_FRAGMENT feature's mapping

const float PI = 3.14159265358979;

void main()
{
    float R = max(length(position), 1e-8);
    float u = atan(position.y, position.x) / (2.0 * PI) + 0.5;
    float v = asin(clamp(position.z / R, -1.0, 1.0)) / PI + 0.5;
    uv = vec2(u, v);
    uAlt = fract(u + 0.5) - 0.5;
    modelPosition = position;
    gl_Position = viewToClip * worldToView * modelToWorld * vec4(position, 1.0);
}
