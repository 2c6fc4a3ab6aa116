// exercises: GLSL 1.10 reading gl_FragColor back after writing it (it is a readable variable within the shader): a partial write of .rgb then .a, gl_FragColor *= a factor, gl_FragColor.rgb used in its own update
#version 110

uniform sampler2D tex;
varying vec2 uv;

void main()
{
    gl_FragColor.rgb = texture2D(tex, uv).rgb;
    gl_FragColor.a = 1.0;
    gl_FragColor.rgb *= 0.7;
    gl_FragColor.rgb = mix(gl_FragColor.rgb, gl_FragColor.bgr, uv.x);
    gl_FragColor.g += gl_FragColor.r * 0.2;
}
