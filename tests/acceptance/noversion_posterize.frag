// exercises: no #version line, posterize post effect with a gamma-aware quantisation (pow before and after floor on a positive base), a uniform level count, GL_ES precision guard
#ifdef GL_ES
precision mediump float;
#endif

uniform sampler2D u_image;
uniform float u_levels;

varying vec2 v_uv;

void main()
{
    float levels = 3.0 + floor(u_levels * 4.0);
    vec3 c = texture2D(u_image, v_uv).rgb;
    c = pow(c + 0.002, vec3(0.6));
    c = floor(c * levels + 0.37) / levels;
    c = pow(c, vec3(1.0 / 0.6));
    gl_FragColor = vec4(c, 1.0);
}
