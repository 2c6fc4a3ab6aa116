// exercises: ES 1.00 post-processing colour matrix (sepia/greyscale) as a constant mat3, uniform float mix amount, highp precision qualifier on a local
#version 100
precision mediump float;

uniform sampler2D u_scene;
uniform float u_amount;

varying vec2 v_uv;

void main()
{
    highp vec4 c = texture2D(u_scene, v_uv);
    mat3 sepia = mat3(0.393, 0.349, 0.272,
                      0.769, 0.686, 0.534,
                      0.189, 0.168, 0.131);
    vec3 s = sepia * c.rgb;
    gl_FragColor = vec4(mix(c.rgb, s, u_amount), c.a);
}
