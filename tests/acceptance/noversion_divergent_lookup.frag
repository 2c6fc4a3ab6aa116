// exercises: no #version line, texture2D inside a branch on an earlier texture read (palette lookup only for masked texels: divergent, W0030), uniform control-flow texture2D before it
#ifdef GL_ES
precision mediump float;
#endif

uniform sampler2D indexMap;
uniform sampler2D palette;
uniform sampler2D fallback;

varying vec2 texCoord;

void main()
{
    vec4 idx = texture2D(indexMap, texCoord);
    vec4 c = vec4(0.0);
    if (idx.a > 0.5)
        c = texture2D(palette, vec2(idx.r, 0.5));
    else
        c = texture2D(fallback, texCoord);
    gl_FragColor = c;
}
