// exercises: no #version line, post-processing chromatic aberration: three texture2D lookups offset radially from the centre, one channel each, GL_ES precision guard, vec2 arithmetic
#ifdef GL_ES
precision mediump float;
#endif

uniform sampler2D u_scene;
uniform float u_strength;

varying vec2 v_uv;

void main()
{
    vec2 dir = v_uv - vec2(0.5);
    vec2 offset = dir * 0.03 * u_strength;
    float r = texture2D(u_scene, v_uv + offset).r;
    float g = texture2D(u_scene, v_uv).g;
    float b = texture2D(u_scene, v_uv - offset).b;
    gl_FragColor = vec4(r, g, b, 1.0);
}
