// exercises: ES 1.00 structs and functions: struct constructor, nested struct, struct assignment and == comparison, arrays of structs and of vec3 filled in loops, in/out/inout parameters, function overloading on parameter type, prototypes before definitions, early return
// pending: E0300 GLSL error: Can't resolve type: IncompatibleOperands("Equal(Struct ...)") (struct == comparison)
#version 100
precision mediump float;

struct Light {
    vec3 dir;
    vec3 color;
};

struct Material {
    vec3 diffuse;
    float shininess;
};

struct Scene {
    Light key;
    Material mat;
};

uniform vec3 u_lightColor;
uniform float u_shininess;
uniform sampler2D u_tex;

varying vec2 v_uv;
varying vec3 v_normal;

float luminance(vec3 c);
float luminance(vec4 c);
void lambert(in Light l, in vec3 n, out float ndotl, inout vec3 acc);

float luminance(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
float luminance(vec4 c) { return luminance(c.rgb) * c.a; }

void lambert(in Light l, in vec3 n, out float ndotl, inout vec3 acc)
{
    ndotl = max(dot(n, l.dir), 0.0);
    if (ndotl <= 0.0) {
        return;
    }
    acc += l.color * ndotl;
}

void main()
{
    vec3 n = normalize(v_normal + vec3(v_uv - 0.5, 0.5));
    Scene scene = Scene(Light(normalize(vec3(0.3, 0.5, 1.0)), u_lightColor),
                        Material(texture2D(u_tex, v_uv).rgb, u_shininess));
    Light fill = Light(normalize(vec3(-0.5, -0.2, 0.8)), vec3(0.2, 0.25, 0.3));
    Light lights[2];
    lights[0] = scene.key;
    lights[1] = fill;
    vec3 acc = vec3(0.1);
    float ndotl[2];
    for (int i = 0; i < 2; i++) {
        lambert(lights[i], n, ndotl[i], acc);
    }
    Light copy = fill;
    bool same = (copy == fill) && !(lights[0] == fill);
    vec3 c = scene.mat.diffuse * acc;
    c += vec3(pow(ndotl[0], 4.0 + 16.0 * scene.mat.shininess)) * 0.2;
    float l = luminance(vec4(c, 1.0));
    gl_FragColor = vec4(mix(c, vec3(l), same ? 0.2 : 0.8), 1.0);
}
