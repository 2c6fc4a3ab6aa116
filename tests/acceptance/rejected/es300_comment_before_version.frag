// exercises: ES 3.00 shader whose leading comment precedes #version 300 es (accepted by many desktop drivers, common in copied tutorial code)
// REJECTED by glslangValidator 12.0.0: "#version: statement must appear first in es-profile shader; before comments or newlines" -- ESSL 3.00 section 3.3 requires #version 300 es on the very first line. Accepted form: ../es300_texture.frag
#version 300 es
precision highp float;

uniform sampler2D uTexture;

in vec2 vTexCoord;

out vec4 fragColor;

void main()
{
    fragColor = texture(uTexture, vTexCoord);
}
