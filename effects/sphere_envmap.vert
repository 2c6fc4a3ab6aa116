#version 150
// ---------------------------------------------------------------------------
// sphere_envmap.vert -- sphere-map environment mapping (GL_SPHERE_MAP style).
//
// What it shows
//   A sphere map is a single 2D image of a perfectly mirroring ball,
//   photographed from far away: it holds the whole environment *as seen from
//   the eye*.  That is why, unlike the cube map, everything is done in EYE
//   (view) space: the map is attached to the viewer, and it is only correct
//   for the view direction it was made for.
//
// The vertex stage passes the eye-space position and eye-space normal; the
// fragment stage computes the reflection and the sphere-map coordinates per
// pixel.  (Fixed-function GL did the texgen per vertex; we do it per pixel
// because the mapping r -> uv is strongly non-linear near the rim of the
// map, where per-vertex interpolation of uv visibly smears the reflection.)
//
// Normals transform with the inverse transpose of the 3x3 model-to-view
// matrix, so that they stay perpendicular under non-uniform scale.
// ---------------------------------------------------------------------------

in vec3 position;
in vec3 normal;

uniform mat4 modelToWorld;
uniform mat4 worldToView;
uniform mat4 viewToClip;

out vec3 viewPosition;      // eye space; the eye sits at the origin
out vec3 viewNormal;        // eye space, renormalised per fragment

void main()
{
    mat4 modelToView = worldToView * modelToWorld;
    vec4 vp = modelToView * vec4(position, 1.0);
    viewPosition = vp.xyz;
    viewNormal = transpose(inverse(mat3(modelToView))) * normal;
    gl_Position = viewToClip * vp;
}
