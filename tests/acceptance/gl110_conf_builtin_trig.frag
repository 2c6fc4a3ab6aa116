// exercises: GLSL 1.10 angle and trigonometry built-ins with every genType overload (float, vec2, vec3, vec4): radians, degrees, sin, cos, tan, asin, acos (arguments kept inside [-1, 1]), atan(y, x) in all four quadrants, atan(y_over_x); arguments kept small so last-bit differences stay invisible
#version 110

varying vec2 uv;

void main()
{
    vec2 p = uv * 2.0 - 1.0;                       // -0.9 .. 0.9
    float r1 = radians(uv.x * 90.0);
    vec2 r2 = radians(vec2(uv * 180.0));
    vec3 r3 = radians(vec3(uv, 0.5) * 45.0);
    vec4 r4 = radians(vec4(30.0, 60.0, 90.0, 120.0) * uv.y);
    float d1 = degrees(r1) / 90.0;                 // uv.x
    vec2 d2 = degrees(r2) / 180.0;
    vec3 d3 = degrees(r3) / 45.0;
    vec4 d4 = degrees(r4) / 120.0;

    float s1 = sin(r1);
    vec2 s2 = sin(r2);
    vec3 c3 = cos(r3);
    vec4 c4 = cos(r4);
    float t1 = tan(p.x * 0.7);
    vec2 t2 = tan(p * 0.6);
    vec3 t3 = tan(vec3(p, 0.3) * 0.5);
    vec4 t4 = tan(vec4(p, -p) * 0.4);

    float as1 = asin(p.x);
    vec2 as2 = asin(p * 0.9);
    vec3 ac3 = acos(vec3(p, -0.5));
    vec4 ac4 = acos(vec4(p.yx, 0.25, -0.75));
    float a1 = atan(p.y, p.x + 0.05);              // quadrant-aware
    vec2 a2 = atan(vec2(p.y, -p.y), vec2(-p.x - 0.05, p.x + 0.05));
    vec3 a3 = atan(vec3(p, 0.5));
    vec4 a4 = atan(vec4(p, p * 3.0), vec4(0.5, -0.5, 1.0, -1.0));

    vec3 col;
    col.r = 0.25 * (d1 + d2.y + d3.x + d4.w) * 0.5 + 0.25 * (s1 + s2.x) + 0.1 * (c3.y + c4.z);
    col.g = 0.5 + 0.1 * (t1 + t2.y + t3.z + t4.w) + 0.1 * (as1 + as2.y) + 0.05 * (ac3.z + ac4.w - 3.0);
    col.b = 0.5 + 0.04 * (a1 + a2.x + a2.y) + 0.05 * (a3.x + a3.z) + 0.03 * (a4.x + a4.y + a4.z + a4.w);
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
