#version 150
// ---------------------------------------------------------------------------
// multitexture.vert -- two textures blended by a function of model position.
//
// What it shows
//   Multitexturing: two independent images are sampled in one pass and
//   combined per pixel.  The blend weight is not stored anywhere; it is
//   computed from the MODEL-space position,
//       w = 0.5 + 0.5 * sin(position.z * frequency),
//   which gives soft bands along the model's z axis.  Model space (not world
//   space) is used so that the bands stick to the object when it moves.
//
// The vertex stage only passes the texture coordinate and the model-space
// position on; the sine is evaluated per fragment, because interpolating a
// per-vertex sin() would flatten the bands into straight ramps whenever the
// mesh is coarser than the wavelength 2*pi/frequency.
// ---------------------------------------------------------------------------

in vec3 position;
in vec2 texcoord;

uniform mat4 modelToWorld;
uniform mat4 worldToView;
uniform mat4 viewToClip;

out vec2 uv;
out vec3 modelPosition;     // model space, drives the blend in the fragment stage

void main()
{
    uv = texcoord;
    modelPosition = position;
    gl_Position = viewToClip * worldToView * modelToWorld * vec4(position, 1.0);
}
