// exercises: GLSL 1.40 steep parallax mapping with a constant-bound layer loop: textureGrad with gradients taken once outside the loop (dFdx/dFdy in uniform flow), break on a depth test, linear interpolation between the last two layers
#version 140

uniform sampler2D heightMap;
uniform sampler2D diffuseMap;
uniform float heightScale;

in vec2 uv;
in vec3 tsView;
out vec4 fragColor;

void main()
{
    vec3 v = normalize(tsView - 0.5 + vec3(0.0, 0.0, 1.0));
    vec2 dx = dFdx(uv);
    vec2 dy = dFdy(uv);
    const int LAYERS = 16;
    float layerDepth = 1.0 / float(LAYERS);
    vec2 delta = v.xy / v.z * heightScale * 0.1 / float(LAYERS);
    vec2 cur = uv;
    float depth = 0.0;
    float sampled = 1.0 - textureGrad(heightMap, cur, dx, dy).r;
    vec2 prev = cur;
    float prevSampled = sampled;
    float prevDepth = 0.0;
    for (int i = 0; i < LAYERS; i++) {
        if (depth >= sampled)
            break;
        prev = cur;
        prevSampled = sampled;
        prevDepth = depth;
        cur -= delta;
        depth += layerDepth;
        sampled = 1.0 - textureGrad(heightMap, cur, dx, dy).r;
    }
    float after = sampled - depth;
    float before = prevSampled - prevDepth;
    float w = after / min(after - before, -1e-4);
    vec2 hit = mix(cur, prev, clamp(w, 0.0, 1.0));
    fragColor = vec4(textureGrad(diffuseMap, hit, dx, dy).rgb, 1.0);
}
