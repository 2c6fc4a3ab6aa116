// exercises: GLSL 1.30 common built-ins with float and vector overloads: abs, sign, floor, trunc, round, roundEven, ceil, fract, mod(genType, float) and mod(genType, genType), min/max/clamp with scalar and vector limits, mix with a float and with a bvec selector (1.30), step and smoothstep with scalar and vector edges; int overloads of abs, sign, min, max, clamp and uint min/max/clamp
#version 130

uniform float edge;
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec2 p = uv * 6.0 - 3.0;                       // -2.7 .. 2.7
    vec4 q = vec4(p, -p.yx) + 0.3;
    float a1 = abs(p.x);
    vec4 a4 = abs(q);
    vec3 s3 = sign(vec3(p, 0.0));
    vec2 f2 = floor(p);
    vec3 t3 = trunc(vec3(p, -p.x));
    vec4 r4 = round(q);
    vec2 re2 = roundEven(p);
    vec4 c4 = ceil(q);
    vec3 fr3 = fract(vec3(p, p.x * p.y));
    float m1 = mod(p.x, 1.5);
    vec2 m2 = mod(p, vec2(1.25, 0.75));
    vec3 m3 = mod(vec3(p, 2.0), 0.8);
    vec2 mn = min(p, 0.5) + min(p, vec2(1.0, -1.0));
    vec3 mx = max(vec3(p, 0.2), vec3(0.0, 0.5, 0.1));
    vec4 cl = clamp(q, -1.0, 1.0) + clamp(q, vec4(-0.5), vec4(0.5, 1.0, 1.5, 2.0));
    vec3 mf = mix(vec3(0.1, 0.2, 0.3), vec3(0.9, 0.6, 0.4), uv.x);
    vec3 mb = mix(vec3(0.2), vec3(0.8), bvec3(p.x > 0.0, false, true));
    float st = step(edge, uv.x);
    vec2 st2 = step(vec2(0.3, 0.6), uv);
    vec3 ss = smoothstep(0.2, 0.8, vec3(uv, uv.x * uv.y));
    vec2 ss2 = smoothstep(vec2(0.0, 0.3), vec2(0.5, 0.9), uv);

    ivec2 ip = ivec2(floor(p));
    ivec2 ia = abs(ip);
    ivec2 isg = sign(ip);
    int imn = min(ip.x, ip.y);
    ivec2 imx = max(ip, ivec2(-1));
    ivec3 icl = clamp(ivec3(ip, ip.x + ip.y), -2, 2);
    uvec2 up = uvec2(ia);
    uvec2 umn = min(up, 2u);
    uint umx = max(up.x, up.y);
    uvec2 ucl = clamp(up, uvec2(1u), uvec2(2u));

    vec3 col = vec3(0.1);
    col.r += 0.05 * (a1 + a4.w) + 0.05 * (s3.x + s3.z + 1.0) + 0.03 * (f2.x + t3.y + 3.0) + 0.02 * (r4.x + re2.y + c4.z);
    col.g += 0.2 * fr3.z + 0.1 * (m1 + m2.y + m3.x) + 0.05 * (mn.x + mx.y + cl.w) + 0.2 * mf.y;
    col.b += 0.1 * mb.x + 0.1 * st + 0.05 * (st2.x + st2.y) + 0.1 * (ss.z + ss2.x);
    col.r += 0.02 * float(ia.x + isg.y + imn + imx.x + icl.z);
    col.b += 0.03 * float(umn.x + umx + ucl.y);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
