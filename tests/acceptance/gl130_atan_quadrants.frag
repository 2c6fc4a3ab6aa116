// exercises: GLSL 1.30 atan(y, x) in all four quadrants (x negative too, the origin avoided), a colour wheel from the angle, atan(y_over_x) on a bounded ratio, radians/degrees round trip
#version 130

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec2 p = uv * 2.0 - 1.0;
    p += vec2(0.013, 0.021);                      // keeps (0, 0) off the pixel centres
    float a = atan(p.y, p.x);                     // -pi .. pi
    float hue = degrees(a) / 360.0 + 0.5;
    vec3 wheel = clamp(abs(mod(hue * 6.0 + vec3(0.0, 4.0, 2.0), 6.0) - 3.0) - 1.0, 0.0, 1.0);
    float r = length(p);
    float ring = smoothstep(0.15, 0.25, r) * (1.0 - smoothstep(0.85, 0.95, r));
    float slope = atan(clamp(p.y / (abs(p.x) + 0.5), -2.0, 2.0)) / radians(90.0);
    fragColor = vec4(mix(vec3(0.1 + 0.2 * slope), wheel, ring), 1.0);
}
