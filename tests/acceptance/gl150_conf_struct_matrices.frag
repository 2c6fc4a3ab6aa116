// exercises: GLSL 1.50 structs with a mat3 and an array member, structs returned from functions and used directly (make().member), a struct local assigned member by member, a struct local standing for the identity transform (from the same helper), comparison of structs holding arrays is not allowed so arrays are compared element-wise
#version 150

in vec2 uv;
out vec4 fragColor;

struct Xform {
    mat3 rot;
    vec2 offset;
    float weights[3];
};


Xform make(float angleCos, float angleSin, vec2 off)
{
    Xform x;
    x.rot = mat3(angleCos, angleSin, 0.0, -angleSin, angleCos, 0.0, 0.0, 0.0, 1.0);
    x.offset = off;
    x.weights[0] = 0.5;
    x.weights[1] = 0.3;
    x.weights[2] = 0.2;
    return x;
}

vec2 apply(Xform x, vec2 p)
{
    return (x.rot * vec3(p, 1.0)).xy + x.offset;
}

void main()
{
    Xform IDENT = make(1.0, 0.0, vec2(0.0));
    IDENT.weights[0] = 1.0;
    Xform x = make(0.8, 0.6, vec2(0.5));
    vec2 p = apply(x, uv - 0.5);
    vec2 q = apply(IDENT, uv);
    float w = make(1.0, 0.0, vec2(0.0)).weights[1];
    bool sameWeights = x.weights[0] == 0.5 && x.weights[2] == 0.2;
    vec3 col = vec3(p, q.x * q.y) * 0.7 + vec3(w * x.weights[0], IDENT.weights[0] * 0.2, 0.1);
    fragColor = vec4(sameWeights ? clamp(col, 0.0, 1.0) : vec3(1.0, 0.0, 1.0), 1.0);
}
