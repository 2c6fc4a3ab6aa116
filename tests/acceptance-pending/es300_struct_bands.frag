#version 300 es
// exercises: ESSL 3.00 structs: nested struct with an array member, struct constructors with an array argument, array of structs constructor Band[3](...), struct as inout and out parameter and as a return type, uniform of a struct type declared separately (zero-filled by the oracle, with a non-zero fallback)
// pending: E0301 validation failed: Composing expects 3 components but 4 were given (an array-of-structs constructor `Band[3](...)` gets a padding argument meant for the padded struct Band)
precision mediump float;

struct Band { float lo; float hi; vec3 color; };
struct Ramp { Band bands[3]; float bias; };
struct Override { vec3 color; float amount; };

uniform Override u_override;
uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

Band warmBand() { return Band(0.0, 0.4, vec3(0.9, 0.4, 0.2)); }

Ramp makeRamp(float bias) {
    Band b[3] = Band[3](warmBand(), Band(0.4, 0.7, vec3(0.3, 0.8, 0.4)), Band(0.7, 1.0, vec3(0.3, 0.4, 0.9)));
    return Ramp(b, bias);
}

void shift(inout Ramp r, float amount) {
    for (int i = 0; i < 3; i++) {
        r.bands[i].lo += amount;
        r.bands[i].hi += amount;
    }
}

void evaluate(Ramp r, float x, out vec3 c) {
    c = vec3(0.0);
    for (int i = 0; i < 3; i++)
        c += r.bands[i].color * (smoothstep(r.bands[i].lo - 0.05, r.bands[i].lo + 0.05, x)
                                 - smoothstep(r.bands[i].hi - 0.05, r.bands[i].hi + 0.05, x));
}

void main() {
    Ramp r = makeRamp(0.1);
    shift(r, r.bias * 0.5);
    float lum = dot(texture(u_tex, v_uv).rgb, vec3(0.333));
    vec3 c;
    evaluate(r, mix(lum, v_uv.x, 0.5), c);
    c = mix(c, u_override.color, clamp(u_override.amount, 0.0, 0.5));
    c += warmBand().color * 0.1 * r.bands[0].hi;
    o_color = vec4(c + 0.1, 1.0);
}
