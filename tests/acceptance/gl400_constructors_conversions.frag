// exercises: #version 400 core constructors and conversions: vec from a scalar, from mixed scalars and vectors, truncation of a longer vector, ivec/uvec/bvec from floats, float(bool), int(bool), uint(int), int(uint), bool(float), mat3 from a mat4, mat4 from a mat3 (identity fill), mat2 from four scalars, diagonal mat3(float), implicit int to float and int to uint conversions (GLSL 4.00)
#version 400 core
uniform sampler2D baseMap;
uniform float scale;

in vec2 vUv;
in vec4 vColor;
out vec4 FragColor;

void main()
{
    vec4 t = texture(baseMap, vUv);
    vec3 a = vec3(0.25);
    vec4 b = vec4(vUv, a.x, 1.0);
    vec4 c = vec4(vColor.xy, vec2(scale));
    vec2 d = vec2(c);                               // truncation
    ivec3 ic = ivec3(t.rgb * 10.0);                  // toward zero
    uvec2 uc = uvec2(vUv * 20.0);
    bvec3 bc = bvec3(t.rgb - vec3(0.5));             // x != 0
    float fb = float(vUv.x > 0.5);
    int ib = int(vUv.y > 0.5);
    uint ui = uint(ic.x + 1);
    int iu = int(uc.y);
    bool bf = bool(scale);
    mat4 m4 = mat4(mat3(0.9));
    mat3 m3 = mat3(m4);
    mat2 m2 = mat2(0.8, 0.1, -0.1, 0.8);
    float implicitF = 3 * 0.1;                       // int promoted to float
    uint implicitU = ui + 2;                         // int literal promoted to uint
    vec3 rgb = m3 * t.rgb * 0.6 + vec3(m2 * d, 0.0) * 0.2;
    rgb += vec3(ic) * 0.01 + vec3(uc, 0u) * 0.005 + vec3(bc) * 0.05;
    rgb += vec3(fb, float(ib), float(bf)) * 0.05 + vec3(float(ui + implicitU) * 0.01, float(iu) * 0.005, implicitF * 0.1);
    FragColor = vec4(rgb * b.w * (c.z + 0.5), m4[3][3]);
}
