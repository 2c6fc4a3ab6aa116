#version 150
// ---------------------------------------------------------------------------
// skybox.vert -- a cube-map sky drawn at the far plane.
//
// What it shows
//   The sky is "infinitely far away": moving the camera must not move the sky,
//   only turning the camera may.  We get that with two tricks.
//
// 1. Rotation-only view.
//   The effect file sets `view: RotationOnly`, so the runtime fills
//   worldToView with the camera's rotation only (its translation column,
//   worldToView[3].xyz, is zeroed).  The unit box around the origin therefore
//   always stays centred on the eye: walking towards a wall of the box never
//   brings it closer.  For the same reason no modelToWorld is used -- the box
//   is not placed anywhere in the world, it *is* the set of view directions.
//
// 2. Depth at the far plane: gl_Position = p.xyww.
//   After the perspective divide, z_ndc = z_clip / w_clip.  Writing w into z
//   makes z_ndc = 1 exactly, i.e. the farthest possible depth, whatever size
//   the box has and whatever the near/far planes are.  The sky can then never
//   hide real geometry.  With `depth_test: false` (our choice) the sky must be
//   drawn first and everything else paints over it; the alternative is to
//   draw it last with depth_compare LessEqual and depth_write false, so that
//   it only fills pixels still at the cleared depth 1.0 (cheaper: no overdraw).
//   (z = w lies exactly on the far clip plane, -w <= z <= w, so it is kept.)
//
// The sampling direction
//   A cube map is indexed by a direction, not a point; its length does not
//   matter.  The direction from the box's centre (the origin) to a vertex is
//   simply the vertex position, so we pass the model-space position through
//   and let the rasteriser interpolate it.  Linear interpolation of the
//   position is exact here (the box faces are planes through which the
//   direction varies linearly), so no per-fragment normalisation is needed.
// ---------------------------------------------------------------------------

in vec3 position;

uniform mat4 worldToView;   // rotation only (view: RotationOnly)
uniform mat4 viewToClip;

out vec3 direction;         // cube-map lookup direction, read by skybox.frag

void main()
{
    direction = position;
    vec4 p = viewToClip * worldToView * vec4(position, 1.0);
    gl_Position = p.xyww;   // z = w  ->  depth 1.0 after the divide
}
