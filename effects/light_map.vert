#version 150
// ---------------------------------------------------------------------------
// light_map.vert -- two sets of texture coordinates, one per unit.
//
// The base texture is addressed by texcoord (it may repeat across a wall);
// the light map by lightcoord, the mesh's light-map layout, where every point
// of the surface has a place of its own (TexCoord1, GL's gl_MultiTexCoord1).
// ---------------------------------------------------------------------------

in vec3 position;
in vec2 texcoord;
in vec2 lightcoord;

uniform mat4 modelToWorld;
uniform mat4 worldToView;
uniform mat4 viewToClip;

out vec2 uv;
out vec2 lightUv;

void main()
{
    uv = texcoord;
    lightUv = lightcoord;
    gl_Position = viewToClip * worldToView * modelToWorld * vec4(position, 1.0);
}
