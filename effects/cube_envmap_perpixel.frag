#version 150
// ---------------------------------------------------------------------------
// cube_envmap_perpixel.frag -- reflect the eye ray per pixel, then sample the
// environment cube map.
//
// Why normalise here
//   Linear interpolation of two unit normals gives a vector that is shorter
//   than 1 in the middle of the triangle.  reflect() assumes a unit N
//   (R = I - 2 (N.I) N is only a mirror when |N| = 1), so N is normalised
//   per fragment.  (I need not be unit for the direction of R to be right,
//   and the cube lookup ignores |R|; I is normalised anyway so that R is a
//   proper unit vector, which keeps the code honest if R is reused.)
//
// Everything is in world space because the cube map is fixed to the world.
// ---------------------------------------------------------------------------

in vec3 worldPosition;
in vec3 worldNormal;

uniform vec3 cameraPosition;     // world space
uniform samplerCube environment;

out vec4 fragColor;

void main()
{
    vec3 N = normalize(worldNormal);
    vec3 I = normalize(worldPosition - cameraPosition);   // eye -> surface
    vec3 R = reflect(I, N);
    fragColor = vec4(texture(environment, R).rgb, 1.0);
}
