#version 150
// ---------------------------------------------------------------------------
// gloss_map.vert -- Blinn-Phong lighting with a per-texel gloss (specular) map.
//
// What it shows
//   Real surfaces are not uniformly shiny: a wet patch, a polished rivet or a
//   varnished board reflects more than the dusty surface around it.  A gloss
//   map stores that "how shiny" factor per texel, so one texture pass can
//   modulate the specular highlight across the surface.
//
// The vertex stage passes what per-pixel lighting in world space needs:
// the texture coordinate, the world position (for the light and view
// directions) and the world normal (inverse transpose of modelToWorld's 3x3
// part, so it stays perpendicular under non-uniform scale).
//
// Feature GLOSS (see the fragment stage): with it, the red channel of
// glossMap scales the highlight; without it, one constant specularStrength
// is used for the whole surface.  The vertex stage is the same for both.
// ---------------------------------------------------------------------------

in vec3 position;
in vec3 normal;
in vec2 texcoord;

uniform mat4 modelToWorld;
uniform mat4 worldToView;
uniform mat4 viewToClip;

out vec2 uv;
out vec3 worldPosition;
out vec3 worldNormal;

void main()
{
    vec4 wp = modelToWorld * vec4(position, 1.0);
    uv = texcoord;
    worldPosition = wp.xyz;
    worldNormal = transpose(inverse(mat3(modelToWorld))) * normal;
    gl_Position = viewToClip * worldToView * wp;
}
