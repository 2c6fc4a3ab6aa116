// exercises: ES 1.00 angle and trigonometry built-ins with float and vector overloads: radians, degrees, sin, cos, tan, asin, acos, atan(y, x), atan(y_over_x), on bounded arguments; precision mediump float
#version 100
precision mediump float;

uniform float u_phase;
uniform sampler2D u_tex;

varying vec2 v_uv;

void main()
{
    vec2 p = v_uv * 2.0 - 1.0;               // -1..1
    float angDeg = degrees(atan(p.y, p.x + 1.5)); // atan(y, x), x > 0
    float a = radians(angDeg) ;               // back to radians
    vec2 sc = vec2(sin(a * 2.0 + u_phase), cos(a * 3.0));
    float t = tan(clamp(p.x, -1.0, 1.0) * 0.7);      // |arg| < pi/2
    vec2 inv = vec2(asin(p.x * 0.9), acos(p.y * 0.9)); // within [-1, 1]
    float slope = atan(p.y * 2.0);            // atan(y_over_x)
    vec3 wave = sin(vec3(p, u_phase) * vec3(3.0, 2.0, 1.0));
    vec4 c;
    c.r = 0.5 + 0.5 * sc.x * sc.y;
    c.g = 0.5 + 0.25 * t + 0.1 * wave.x;
    c.b = inv.x / 3.14159 + 0.5 * (inv.y / 3.14159) + 0.1 * wave.y;
    c.a = 1.0;
    c.rgb = mix(c.rgb, texture2D(u_tex, v_uv).rgb, 0.25 + 0.1 * slope);
    gl_FragColor = clamp(c, 0.0, 1.0);
}
