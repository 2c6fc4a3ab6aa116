#version 150
// ---------------------------------------------------------------------------
// cube_envmap_perpixel.vert -- cube-map environment mapping, reflection per
// FRAGMENT.
//
// What it shows
//   The same mirror as cube_envmap, but the reflection vector
//       R = reflect(I, N) = I - 2 (N . I) N
//   is evaluated for every pixel.  The vertex stage therefore only hands over
//   the two quantities that DO interpolate linearly: the world-space position
//   and the world-space normal.  The fragment stage rebuilds I and R from
//   them, so the reflection stays sharp and stable even on a coarse mesh.
//
// World space
//   As before, the cube map is attached to the world, so everything is done
//   in world space; the camera's world position comes in as cameraPosition.
//
// Normals use the inverse transpose of modelToWorld's 3x3 part, so they stay
// perpendicular to the surface under non-uniform scale.
// ---------------------------------------------------------------------------

in vec3 position;
in vec3 normal;

uniform mat4 modelToWorld;
uniform mat4 worldToView;
uniform mat4 viewToClip;

out vec3 worldPosition;
out vec3 worldNormal;       // not unit length after interpolation: renormalised per fragment

void main()
{
    vec4 wp = modelToWorld * vec4(position, 1.0);
    worldPosition = wp.xyz;
    worldNormal = transpose(inverse(mat3(modelToWorld))) * normal;
    gl_Position = viewToClip * worldToView * wp;
}
