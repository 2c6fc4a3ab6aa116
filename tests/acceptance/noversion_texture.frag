// exercises: no #version line, uniform sampler2D named `texture` with texture2D, alpha test via discard
#ifdef GL_ES
precision mediump float;
#endif

uniform sampler2D texture;
uniform float alphaCutoff;

varying vec2 texCoord;

void main()
{
    vec4 c = texture2D(texture, texCoord);
    if (c.a < alphaCutoff)
        discard;
    gl_FragColor = c;
}
