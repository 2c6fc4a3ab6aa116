#version 150
// ---------------------------------------------------------------------------
// multitexture_light.vert -- day/night texturing switched by lighting.
//
// What it shows
//   A planet-style effect: where the surface is lit we show the day texture
//   (shaded by the lights), where it is in shadow we show the night texture
//   (city lights, which glow by themselves and are therefore NOT shaded).
//   The blend weight is the diffuse lighting itself, computed per fragment
//   from two point lights.
//
// The vertex stage provides what the fragment stage needs for per-pixel
// diffuse lighting in world space (the lights are given in world space):
// the world position (for the light directions) and the world normal,
// transformed by the inverse transpose of modelToWorld's 3x3 part so that it
// stays perpendicular to the surface under non-uniform scale.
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
