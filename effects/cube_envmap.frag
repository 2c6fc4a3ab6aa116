#version 150
// ---------------------------------------------------------------------------
// cube_envmap.frag -- sample the environment with the interpolated reflection.
//
// The vertex stage computed a unit world-space reflection vector per vertex;
// the rasteriser interpolated it linearly, so here it is slightly shorter
// than unit length.  That does not matter: a cube-map lookup only uses the
// direction (the major axis picks the face, the ratio of the other two gives
// the position on it), so no normalize() is needed.
//
// The sampler clamps on s, t and r: at a face border filtering must not wrap
// to the opposite border of the same face.
// ---------------------------------------------------------------------------

in vec3 reflection;

uniform samplerCube environment;

out vec4 fragColor;

void main()
{
    fragColor = vec4(texture(environment, reflection).rgb, 1.0);
}
