// exercises: GLSL 1.10 geometric built-ins with every genType overload: length, distance, dot, normalize (of vectors kept away from zero), cross (vec3 only), faceforward (both orientations), reflect, refract (eta < 1 and a total-internal-reflection case returning zero)
// pending: E0300 Can't resolve type: BuiltinArgumentsInvalid("Dot") (the float genType overloads of dot, normalize, reflect, refract, faceforward are refused)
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
    float dt1 = dot(uv.x, uv.y);
    float dt4 = dot(vec4(uv, 1.0, 0.5), vec4(0.25));
    float n1 = normalize(uv.x - 1.0);                // -1
    vec2 n2 = normalize(p + vec2(0.0, 0.6));
    vec3 n = normalize(vec3(p, 0.8));
    vec4 n4 = normalize(vec4(p, 0.5, 0.5));
    vec3 l = normalize(lightDir + vec3(0.0, 0.0, 1.0));
    vec3 c = cross(n, l);
    vec3 i = normalize(vec3(p, -1.0));
    vec3 ff = faceforward(n, i, n);                  // flips n to face against i
    vec2 ff2 = faceforward(vec2(0.0, 1.0), n2, vec2(0.0, -1.0));
    vec3 rf = reflect(i, n);
    vec2 rf2 = reflect(vec2(p.x, -0.5), vec2(0.0, 1.0));
    vec3 rr = refract(i, n, 0.66);
    vec3 tir = refract(normalize(vec3(0.9, 0.0, -0.1)), vec3(0.0, 0.0, 1.0), 1.5);   // total internal reflection: zero
    float r1 = refract(-1.0, 1.0, 0.9);

    vec3 col;
    col.r = 0.4 * l2 + 0.2 * l3 + 0.1 * l4 + 0.2 * l1 + 0.1 * (d1 + d2) + 0.05 * (d3 + d4) + 0.1 * dt1;
    col.g = 0.3 * dt4 + 0.1 * (n1 + 1.0) + 0.2 * n2.y + 0.2 * n4.z + 0.3 * abs(c.x) + 0.2 * (ff.z + 1.0) * 0.5;
    col.b = 0.3 * (rf.z * 0.5 + 0.5) + 0.2 * rf2.y + 0.2 * (-rr.z) + 0.1 * length(tir) + 0.1 * ff2.y + 0.05 * r1;
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
