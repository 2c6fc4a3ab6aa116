// exercises: GLSL 1.10 geometric built-ins on their vector overloads (vec2, vec3, vec4) and length/distance on float: length, distance, dot, normalize (of vectors kept away from zero), cross, faceforward (both orientations), reflect, refract (eta < 1 and a total-internal-reflection case returning zero)
#version 110

uniform vec3 lightDir;
varying vec2 uv;

void main()
{
    vec2 p = uv - 0.5;
    float l1 = length(uv.x - 0.5);
    float l2 = length(p);
    float l3 = length(vec3(p, 0.5));
    float l4 = length(vec4(p, 0.3, 0.4));
    float d1 = distance(uv.x, 0.25);
    float d2 = distance(uv, vec2(0.3, 0.7));
    float d3 = distance(vec3(uv, 0.0), vec3(0.5));
    float d4 = distance(vec4(uv, 0.0, 1.0), vec4(1.0));
    float dt2 = dot(uv, vec2(0.5, 0.25));
    float dt4 = dot(vec4(uv, 1.0, 0.5), vec4(0.25));
    vec2 n2 = normalize(p + vec2(0.0, 0.6));
    vec3 n = normalize(vec3(p, 0.8));
    vec4 n4 = normalize(vec4(p, 0.5, 0.5));
    vec3 l = normalize(lightDir + vec3(0.0, 0.0, 1.0));
    vec3 c = cross(n, l);
    vec3 i = normalize(vec3(p, -1.0));
    vec3 ff = faceforward(n, i, n);                  // keeps n: it faces against i
    vec3 ffFlip = faceforward(n, -i, n);             // flips n
    vec2 ff2 = faceforward(vec2(0.0, 1.0), n2, vec2(0.0, -1.0));
    vec4 ff4 = faceforward(n4, vec4(0.0, 0.0, 1.0, 0.0), n4);
    vec3 rf = reflect(i, n);
    vec2 rf2 = reflect(vec2(p.x, -0.5), vec2(0.0, 1.0));
    vec4 rf4 = reflect(vec4(i, 0.0), vec4(0.0, 0.0, 1.0, 0.0));
    vec3 rr = refract(i, n, 0.66);
    vec2 rr2 = refract(normalize(vec2(p.x, -1.0)), vec2(0.0, 1.0), 0.9);
    vec3 tir = refract(normalize(vec3(0.9, 0.0, -0.1)), vec3(0.0, 0.0, 1.0), 1.5);   // total internal reflection: zero

    vec3 col;
    col.r = 0.4 * l2 + 0.2 * l3 + 0.1 * l4 + 0.2 * l1 + 0.1 * (d1 + d2) + 0.05 * (d3 + d4) + 0.1 * dt2;
    col.g = 0.3 * dt4 + 0.2 * n2.y + 0.2 * n4.z + 0.3 * abs(c.x) + 0.1 * (ff.z - ffFlip.z) + 0.1 * (ff4.z + 1.0);
    col.b = 0.3 * (rf.z * 0.5 + 0.5) + 0.2 * rf2.y + 0.2 * (-rr.z) + 0.1 * length(tir) + 0.1 * ff2.y + 0.05 * (rf4.z + 1.0) - 0.1 * rr2.y;
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
