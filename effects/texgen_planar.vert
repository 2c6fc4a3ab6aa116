#version 150
// ---------------------------------------------------------------------------
// texgen_planar.vert -- planar texture-coordinate generation
// (GL_OBJECT_LINEAR style).
//
// What it shows
//   The mesh needs no texture coordinates at all: they are generated from
//   the model-space position, as if the image were projected onto the
//   object along a direction, like a slide projector with parallel light.
//
// The math
//   Each coordinate is a plane equation evaluated at the vertex:
//       u = dot(vec4(position, 1), planeS) = Sx*x + Sy*y + Sz*z + Sw
//       v = dot(vec4(position, 1), planeT)
//   (Sx, Sy, Sz) is the direction along which u grows, its length is how
//   many texture repeats per model unit, and Sw shifts the image.  The
//   defaults planeS = (1,0,0,0), planeT = (0,1,0,0) project the texture
//   along the z axis: u = x, v = y.
//   Because position is in MODEL space the texture moves with the object
//   (OBJECT_LINEAR); using the world position instead would make the object
//   slide through a fixed projected image (EYE/world-linear).
//
// Since u and v are linear (affine) in the position, computing them per
// vertex and interpolating is exact -- no need for per-fragment work.
// Surfaces parallel to the projection direction get the texture smeared
// into stripes, the characteristic artefact of planar mapping.
// ---------------------------------------------------------------------------

in vec3 position;

uniform mat4 modelToWorld;
uniform mat4 worldToView;
uniform mat4 viewToClip;
uniform vec4 planeS;
uniform vec4 planeT;

out vec2 uv;

void main()
{
    vec4 p = vec4(position, 1.0);
    uv = vec2(dot(p, planeS), dot(p, planeT));
    gl_Position = viewToClip * worldToView * modelToWorld * p;
}
