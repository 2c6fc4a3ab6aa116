#version 150
// ---------------------------------------------------------------------------
// texgen_cylindrical.vert -- cylindrical texture-coordinate generation.
//
// What it shows
//   The image is wrapped around the model like a label around a can.  The
//   coordinates are generated from the model-space position, with z as the
//   cylinder's axis:
//       u = atan(y, x) / (2*pi) + 0.5     angle around the axis, 0..1
//       v = z / height + 0.5              height along the axis; z in
//                                         [-height/2, height/2] -> v in [0, 1]
//   atan(y, x) (the two-argument form, C's atan2) returns the angle in
//   (-pi, pi], so u covers [0, 1] once per turn.
//
// The seam
//   At the -x half-axis the angle jumps from +pi to -pi, i.e. u jumps from 1
//   back to 0.  A triangle whose corners lie on both sides of it gets, say,
//   u = 0.98 at one corner and u = 0.02 at another, and the rasteriser
//   interpolates ALL the way from 0.98 down to 0.02: the whole texture,
//   squeezed backwards into one thin strip of triangles.  The large uv
//   derivatives there also pick the coarsest mip level, so the strip is a
//   blurry band.
//
//   The runtime duplicates the vertices on the seam.  That is the classic fix
//   for AUTHORED coordinates, where one copy can carry u = 0 and the other
//   u = 1.  Here, though, u is computed from the position, and both copies
//   have the same position -- they get the same u, so duplication alone
//   cannot remove the seam of a generated mapping (it is harmless, though).
//
//   So we use a second coordinate with its seam elsewhere (Tarini 2011,
//   "Cylindrical and toroidal parameterizations without vertex seams"):
//       uAlt = fract(u + 0.5) - 0.5      in [-0.5, 0.5), jumps at angle 0
//   uAlt equals u modulo 1, so with a Repeat sampler both name the same
//   texel; but their jumps are on opposite sides of the cylinder, so every
//   triangle has at least one of the two interpolating smoothly.  The
//   fragment stage picks, per triangle, the one that varies less on screen.
//   u and v themselves are still computed here, in the vertex stage.
// ---------------------------------------------------------------------------

in vec3 position;

uniform mat4 modelToWorld;
uniform mat4 worldToView;
uniform mat4 viewToClip;
uniform float height;        // length of the model along z that the image covers

out vec2 uv;                 // (u, v), seam at angle +-pi
out float uAlt;              // u with its seam moved to angle 0
out vec3 modelPosition;      // the position, for the PER_FRAGMENT feature's mapping

const float PI = 3.14159265358979;

void main()
{
    float u = atan(position.y, position.x) / (2.0 * PI) + 0.5;
    float v = position.z / height + 0.5;
    uv = vec2(u, v);
    uAlt = fract(u + 0.5) - 0.5;
    modelPosition = position;
    gl_Position = viewToClip * worldToView * modelToWorld * vec4(position, 1.0);
}
