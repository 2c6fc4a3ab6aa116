// exercises: no #version line, #ifdef GL_ES precision, texture2D with a shade factor, alpha from the texture
#ifdef GL_ES
precision mediump float;
#endif

uniform sampler2D flagTexture;

varying vec2 vTexCoord;
varying float vShade;

void main()
{
    vec4 c = texture2D(flagTexture, vTexCoord);
    gl_FragColor = vec4(c.rgb * vShade, c.a);
}
