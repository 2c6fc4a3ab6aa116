// exercises: GLSL 1.30 angle and trigonometry built-ins on float and vector arguments: radians, degrees, sin, cos, tan, asin, acos, atan(y, x), atan(y_over_x), all on bounded inputs (no asin/acos outside [-1, 1], small angles)
#version 130

uniform float phase;

in vec2 texCoord;
out vec4 fragColor;

void main()
{
    vec2 p = texCoord * 2.0 - 1.0;              // [-1, 1]
    float angleDeg = 90.0 * p.x + 30.0 * phase; // at most about 116 degrees
    float a = radians(angleDeg);
    vec2 s = sin(vec2(a, a * 0.5));
    vec2 c = cos(vec2(a, a * 0.5));
    float t = tan(a * 0.4);                      // |a * 0.4| < 0.82 rad: far from the pole

    float as = asin(clamp(p.y * 0.9, -1.0, 1.0));
    vec3 ac = acos(clamp(vec3(p, p.x * p.y) * 0.95, -1.0, 1.0));
    float at2 = atan(p.y, p.x + 1.5);            // x > 0: away from the origin
    vec2 at1 = atan(p * 2.0);

    float back = degrees(at2) / 180.0 + 0.5;

    vec3 col;
    col.r = 0.5 + 0.25 * s.x + 0.25 * c.y;
    col.g = 0.5 + 0.2 * t + 0.15 * as;
    col.b = (ac.x + ac.y + ac.z) / (3.0 * 3.14159265) * 0.6 + 0.2 * back + 0.1 * at1.x * at1.y;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
