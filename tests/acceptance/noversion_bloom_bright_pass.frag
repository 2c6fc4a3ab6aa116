// exercises: no #version line, bloom bright pass: luminance threshold with a smoothstep knee, a 5-tap cross of texture2D lookups at uniform offsets, dot with luma weights, GL_ES precision guard
#ifdef GL_ES
precision mediump float;
#endif

uniform sampler2D u_scene;
uniform float u_threshold;
uniform vec2 u_texelSize;

varying vec2 v_uv;

vec3 brightPart(vec3 c)
{
    float l = dot(c, vec3(0.2126, 0.7152, 0.0722));
    float k = smoothstep(u_threshold * 0.5, u_threshold * 0.5 + 0.3, l);
    return c * k;
}

void main()
{
    vec2 o = u_texelSize * 0.02;
    vec3 sum = brightPart(texture2D(u_scene, v_uv).rgb) * 0.4;
    sum += brightPart(texture2D(u_scene, v_uv + vec2(o.x, 0.0)).rgb) * 0.15;
    sum += brightPart(texture2D(u_scene, v_uv - vec2(o.x, 0.0)).rgb) * 0.15;
    sum += brightPart(texture2D(u_scene, v_uv + vec2(0.0, o.y)).rgb) * 0.15;
    sum += brightPart(texture2D(u_scene, v_uv - vec2(0.0, o.y)).rgb) * 0.15;
    gl_FragColor = vec4(sum, 1.0);
}
