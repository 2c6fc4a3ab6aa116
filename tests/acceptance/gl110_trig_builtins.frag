// exercises: GLSL 1.10 angle and trigonometry built-ins: radians, degrees, sin, cos, tan, asin, acos, atan(y, x), atan(y_over_x), on float and vec2/vec3/vec4 arguments within their defined ranges
#version 110

uniform float phase;

varying vec2 uv;
varying vec3 tint;

void main()
{
    // angles in degrees, turned into radians (every component of a vec3 at once)
    vec3 deg = vec3(30.0, 45.0, 60.0) * (uv.x + 0.5);
    vec3 rad = radians(deg);
    vec3 s = sin(rad);
    vec3 c = cos(rad + phase);
    // tan on a small range, well away from its poles
    vec2 t = tan(vec2(uv.y, uv.x) * 0.7);

    // inverse functions on arguments in [-1, 1]
    float a = asin(clamp(uv.x * 1.8 - 0.9, -1.0, 1.0));
    float b = acos(clamp(uv.y * 1.8 - 0.9, -1.0, 1.0));
    float polar = atan(uv.y - 0.45, uv.x + 0.2);    // two-argument form, x kept positive
    float slope = atan(t.x);                         // one-argument form
    vec4 back = degrees(vec4(a, b, polar, slope)) / 360.0;

    vec3 color = 0.5 + 0.25 * (s - c);
    color += 0.15 * vec3(back.x + 0.25, back.y, back.z + 0.5);
    color = mix(color, tint, 0.2 + 0.1 * t.y);
    gl_FragColor = vec4(clamp(color + 0.1 * back.w, 0.0, 1.0), 1.0);
}
