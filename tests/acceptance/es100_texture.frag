// exercises: #version 100, precision mediump float, texture2D, gl_FragColor
#version 100
precision mediump float;

uniform sampler2D s_texture;

varying vec2 v_texCoord;

void main()
{
    gl_FragColor = texture2D(s_texture, v_texCoord);
}
