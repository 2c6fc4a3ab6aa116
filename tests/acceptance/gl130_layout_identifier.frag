// exercises: GLSL 1.30 `layout` as an ordinary identifier (a keyword only from 1.40), a texture atlas layout helper, texture()
#version 130

uniform sampler2D atlas;
uniform vec4 layout; // x, y offset and width, height of the sprite in the atlas

in vec2 texCoord;
out vec4 fragColor;

void main()
{
    vec2 uv = layout.xy + fract(texCoord) * layout.zw;
    fragColor = texture(atlas, uv);
}
