#version 150
// ---------------------------------------------------------------------------
// texture.vert -- plain texture mapping.
//
// What it shows
//   The basic case every other effect builds on: each vertex carries a
//   texture coordinate (u, v) chosen by the modeller, the rasteriser
//   interpolates it across the triangle (perspective-correctly: it
//   interpolates uv/w and 1/w linearly in screen space and divides), and the
//   fragment stage looks the colour up.
//
// The transform chain is the standard one:
//   model space --modelToWorld--> world --worldToView--> view (eye)
//   --viewToClip--> clip space, written to gl_Position.
// ---------------------------------------------------------------------------

in vec3 position;
in vec2 texcoord;

uniform mat4 modelToWorld;
uniform mat4 worldToView;
uniform mat4 viewToClip;

out vec2 uv;

void main()
{
    uv = texcoord;
    gl_Position = viewToClip * worldToView * modelToWorld * vec4(position, 1.0);
}
