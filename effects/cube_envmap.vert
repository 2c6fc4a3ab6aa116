#version 150
// ---------------------------------------------------------------------------
// cube_envmap.vert -- cube-map environment mapping, reflection per VERTEX.
//
// What it shows
//   A mirror-like object reflecting its surroundings, stored in a cube map.
//   The eye ray I hits the surface with normal N and bounces off as
//       R = reflect(I, N) = I - 2 (N . I) N       (I, N unit vectors)
//   and the colour seen is whatever the environment shows in direction R.
//   Here R is computed once per vertex and interpolated, like classic
//   fixed-function GL_REFLECTION_MAP texgen; compare cube_envmap_perpixel.
//
// Why world space
//   The cube map is fixed to the world (its faces are +X, -X, ... of the
//   world), so R must be expressed in world coordinates.  If we reflected in
//   view space the environment would turn with the camera, as if it were
//   glued to the viewer's head.
//
// Getting the camera into world space without a cameraPosition uniform
//   worldToView maps a world point x to  M x + t,  with M = mat3(worldToView)
//   (rotation, possibly scale) and t = worldToView[3].xyz.  The camera is the
//   point that lands on the view-space origin:  M c + t = 0, so
//       c = -(inverse(M) * t).
//   inverse(M) is also the matrix that brings view-space directions back to
//   world space; for a pure rotation it equals transpose(M).  (We compute it
//   per vertex for clarity; a real engine would pass it as a uniform.)
//
// Normals
//   Normals transform with the inverse transpose of modelToWorld's 3x3 part,
//   so that they stay perpendicular to the surface under non-uniform scale.
//
// Cost of per-vertex reflection
//   R varies non-linearly across a triangle, so interpolating it blurs and
//   bends the reflection on coarse meshes; highlights can swim as the mesh
//   moves.  The per-pixel version fixes this at the price of fragment work.
// ---------------------------------------------------------------------------

in vec3 position;
in vec3 normal;

uniform mat4 modelToWorld;
uniform mat4 worldToView;
uniform mat4 viewToClip;

out vec3 reflection;        // world-space reflection vector, read by the fragment stage

void main()
{
    vec4 worldPosition = modelToWorld * vec4(position, 1.0);

    // view -> world for directions, and the camera position in world space
    mat3 viewToWorldDir = inverse(mat3(worldToView));
    vec3 cameraWorld = -(viewToWorldDir * worldToView[3].xyz);

    mat3 normalMatrix = transpose(inverse(mat3(modelToWorld)));
    vec3 N = normalize(normalMatrix * normal);
    vec3 I = normalize(worldPosition.xyz - cameraWorld);   // eye -> surface

    reflection = reflect(I, N);

    gl_Position = viewToClip * worldToView * worldPosition;
}
