#version 300 es
// exercises: ESSL 3.00 structs whose layout needs padding in WGSL: vec3 followed by float, float followed by vec3, vec2 + vec3 + float, arrays of such structs copied whole, element assignment from a constructor, member writes through an array index, returning one from a function, nested struct holding a vec3 array
precision highp float;

struct A { vec3 dir; float len; };
struct B { float w; vec3 color; };
struct C { vec2 uv; vec3 tint; float k; };
struct Holder { A a; vec3 extra[2]; B b; };

uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

C makeC(vec2 uv) {
    C r;
    r.uv = uv;
    r.tint = vec3(uv, 1.0 - uv.x);
    r.k = 0.5;
    return r;
}

void main() {
    A as[3];
    for (int i = 0; i < 3; i++) {
        as[i].dir = vec3(float(i), 1.0, v_uv.x);
        as[i].len = float(i + 1) * 0.25;
    }
    B bs[2];
    bs[0] = B(0.3, vec3(0.9, 0.5, 0.2));
    bs[1].w = 0.6;
    bs[1].color = vec3(0.2, 0.5, 0.9);
    A copy[3] = as;
    copy[1].len += 0.5;
    C cc = makeC(v_uv);
    Holder h;
    h.a = copy[1];
    h.extra[0] = vec3(0.1, 0.2, 0.3);
    h.extra[1] = cc.tint;
    h.b = bs[1];
    vec3 tex = texture(u_tex, cc.uv).rgb;
    vec3 c = tex * 0.4;
    c += 0.1 * as[2].dir * as[0].len + 0.2 * vec3(copy[1].len - 1.0, h.a.len - 1.0, h.a.dir.z);
    c += bs[0].color * bs[0].w * 0.3 + h.b.color * h.b.w * 0.3;
    c += 0.1 * (h.extra[0] + h.extra[1]) * cc.k;
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
