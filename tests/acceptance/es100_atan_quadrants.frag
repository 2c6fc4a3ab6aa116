// exercises: ES 1.00 atan(y, x) in all four quadrants and on the axes (x < 0 with y of either sign), atan(y_over_x), a polar colour wheel with the angle mapped to hue by cosine offsets, length for the radius
#version 100
precision highp float;

uniform float u_rotation;

varying vec2 v_uv;

void main()
{
    vec2 p = v_uv * 2.0 - 1.0 + vec2(0.013, 0.007);   // keeps the origin off pixel centres
    float a = atan(p.y, p.x);                          // -pi..pi
    float b = atan(p.y, -abs(p.x) - 0.05);             // left half-plane only
    float s = atan(p.y / (abs(p.x) + 0.1));
    float h = a / 6.2831853 + 0.5 + u_rotation * 0.1;
    vec3 wheel = 0.5 + 0.5 * cos(6.2831853 * (h + vec3(0.0, 0.333, 0.667)));
    float r = length(p);
    vec3 c = mix(vec3(0.9), wheel, smoothstep(0.0, 0.6, r));
    c = mix(c, vec3(b / 6.2831853 + 0.5, s / 3.1415926 + 0.5, 0.5), 0.25);
    gl_FragColor = vec4(c, 1.0);
}
