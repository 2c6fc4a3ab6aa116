// exercises: GLSL 1.30 user functions: prototypes before definitions, in/out/inout/const in parameters, overloading on float/vec3/int, struct return values, arrays as parameters, out parameter written in both branches, early return
// pending: E0300 GLSL error: Expected Void, Struct or a type, found In (const in parameter qualifier)
#version 130

struct Light {
    vec3 dir;
    vec3 color;
};

float luminance(vec3 c);
float luminance(float c);
void shade(in Light l, const in vec3 n, out vec3 diffuse, inout float energy);
Light makeLight(vec3 d, vec3 c);
int pick(int a, int b);
float sum3(float v[3]);

uniform vec3 lightColor;

in vec3 normal;
in vec2 uv;
out vec4 fragColor;

float luminance(vec3 c) { return dot(c, vec3(0.2126, 0.7152, 0.0722)); }
float luminance(float c) { return c; }

Light makeLight(vec3 d, vec3 c)
{
    Light l;
    l.dir = normalize(d);
    l.color = c;
    return l;
}

void shade(in Light l, const in vec3 n, out vec3 diffuse, inout float energy)
{
    float ndotl = dot(n, l.dir);
    if (ndotl <= 0.0) {
        diffuse = vec3(0.0);
        return;
    }
    diffuse = l.color * ndotl;
    energy -= 0.25 * ndotl;
}

int pick(int a, int b) { return a > b ? a : b; }

float sum3(float v[3]) { return v[0] + v[1] + v[2]; }

void main()
{
    vec3 n = normalize(normal - 0.5 + vec3(0.0, 0.0, 0.8));
    Light key = makeLight(vec3(0.4, 0.6, 1.0), lightColor);
    Light fill = makeLight(vec3(-0.7, 0.1, 0.5), vec3(0.2, 0.25, 0.4));
    float energy = 1.0;
    vec3 d0, d1;
    shade(key, n, d0, energy);
    shade(fill, n, d1, energy);
    float w[3] = float[3](uv.x, uv.y, 0.25);
    int m = pick(int(uv.x * 4.0), int(uv.y * 4.0));
    vec3 col = d0 + d1 + vec3(0.05) * float(m);
    col *= 0.7 + 0.3 * luminance(vec3(uv, energy)) + 0.05 * luminance(sum3(w));
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
