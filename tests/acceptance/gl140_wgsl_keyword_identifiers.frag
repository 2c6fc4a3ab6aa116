// exercises: GLSL 1.40 identifiers that are WGSL keywords or WGSL built-in names but ordinary names in GLSL: locals let, var, fn, loop, override, ptr, ref, bitcast, select, f32, vec2f, array, alias, enable, requires, diagnostic, continuing; a struct with members named var and ref; a function named select; a uniform named meta
#version 140

struct Pair {
    float var;
    float ref;
};

uniform float meta;
uniform sampler2D image;

in vec2 uv;
out vec4 fragColor;

vec3 select(vec3 a, vec3 b, float t) { return mix(a, b, t); }

void main()
{
    float let = 0.25;
    vec3 var = texture(image, uv).rgb;
    int fn = 2;
    float loop = 0.0;
    for (int override = 0; override < fn; override++)
        loop += 0.1;
    float ptr = 0.3, ref = 0.6;
    float bitcast = ptr * ref;
    float f32 = 0.5;
    vec2 vec2f = uv * f32;
    float array[2] = float[2](0.2, 0.4);
    float alias = array[1] - array[0];
    bool enable = meta > 0.0, requires = true;
    float diagnostic = enable && requires ? 1.0 : 0.5;
    float continuing = let + loop;
    Pair p = Pair(bitcast, alias);
    vec3 c = select(var, vec3(vec2f, continuing), p.var + p.ref) * diagnostic;
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
