#version 150
// ---------------------------------------------------------------------------
// skybox.frag -- look the sky up in a cube map.
//
// The interpolated direction from the box centre picks a texel of the cube
// map: the largest-magnitude component selects the face, the other two
// (divided by it) give the 2D coordinate on that face.  No normalisation is
// required because cube-map lookup ignores the length of the direction.
//
// No lighting: the sky is the light source of the scene, not a lit surface,
// so there is no normal attribute and there are no light uniforms.
//
// Seams: the sampler uses ClampToEdge on s, t and r so that filtering at a
// face border never wraps around to the opposite border of the same face.
// (Filtering *across* faces is the job of seamless cube-map filtering,
// GL_TEXTURE_CUBE_MAP_SEAMLESS, a global GL state the runtime is expected to
// enable; without it a faint line can show along the cube edges, most
// visibly at the small mip levels.)
// ---------------------------------------------------------------------------

in vec3 direction;

uniform samplerCube skybox;

out vec4 fragColor;

void main()
{
    fragColor = vec4(texture(skybox, direction).rgb, 1.0);
}
