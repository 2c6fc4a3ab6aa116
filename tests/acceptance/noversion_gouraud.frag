// exercises: no #version line, #ifdef GL_ES precision guard, gl_FragColor from interpolated varying
#ifdef GL_ES
precision mediump float;
#endif

varying vec4 v_color;

void main()
{
    gl_FragColor = v_color;
}
