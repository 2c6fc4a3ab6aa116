// exercises: GLSL 1.50 structs with matrix and array members, struct constructors taking a matrix and an array, structs returned from functions and used directly (make().member), a struct local assigned member by member, a const struct, comparison of structs holding arrays is not allowed so arrays are compared element-wise
// pending: E0300 unsupported matrix of the form matCx2 (in this case mat2x2) in std140 block layout (a mat2 member of a struct used only for a const and locals); with mat3 instead: a struct constructor taking an array argument, Xform(..., float[3](...)), fails (Composing 2's component type is not expected), and so does x.weights = float[3](...)
#version 150

in vec2 uv;
out vec4 fragColor;

struct Xform {
    mat2 rot;
    vec2 offset;
    float weights[3];
};

const Xform IDENT = Xform(mat2(1.0), vec2(0.0), float[3](1.0, 0.0, 0.0));

Xform make(float angleCos, float angleSin, vec2 off)
{
    Xform x;
    x.rot = mat2(angleCos, angleSin, -angleSin, angleCos);
    x.offset = off;
    x.weights = float[3](0.5, 0.3, 0.2);
    return x;
}

vec2 apply(Xform x, vec2 p)
{
    return x.rot * p + x.offset;
}

void main()
{
    Xform x = make(0.8, 0.6, vec2(0.5));
    vec2 p = apply(x, uv - 0.5);
    vec2 q = apply(IDENT, uv);
    float w = make(1.0, 0.0, vec2(0.0)).weights[1];
    bool sameWeights = x.weights[0] == 0.5 && x.weights[2] == 0.2;
    vec3 col = vec3(p, q.x * q.y) * 0.7 + vec3(w * x.weights[0], IDENT.weights[0] * 0.2, 0.1);
    fragColor = vec4(sameWeights ? clamp(col, 0.0, 1.0) : vec3(1.0, 0.0, 1.0), 1.0);
}
