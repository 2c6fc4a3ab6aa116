// exercises: #version 410 core a centroid-qualified input (the classic fix for atlas bleeding under MSAA), a smooth input next to it, an atlas tile lookup clamped half a texel inside the tile with textureLod
#version 410 core
uniform sampler2D atlas;
uniform vec2 tileOrigin;

centroid in vec2 vTileUv;
in vec3 vTint;
out vec4 FragColor;

void main()
{
    vec2 tileSize = vec2(0.5);
    vec2 halfTexel = 0.5 / vec2(textureSize(atlas, 0));
    vec2 local = clamp(fract(vTileUv * 2.0) * tileSize, halfTexel, tileSize - halfTexel);
    vec3 c = textureLod(atlas, (tileOrigin - 0.25) * 0.5 + local, 0.0).rgb;
    FragColor = vec4(c * (0.6 + 0.4 * vTint), 1.0);
}
