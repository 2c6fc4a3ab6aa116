#version 300 es
// exercises: ESSL 3.00 std140 uniform block with an instance name holding an array of structs with vec3 members and a nested struct placed first, const int sizes, highp int count
precision mediump float;

const int MAX_LIGHTS = 4;

struct Range {
    float start;
    float end;
};

struct Light {
    Range range;
    vec3 position;
    vec3 color;
};

layout(std140) uniform Lighting {
    Light lights[MAX_LIGHTS];
    vec3 ambient;
    highp int count;
} u_lighting;

uniform sampler2D u_albedo;

in vec3 v_worldPos;
in vec3 v_normal;
in vec2 v_uv;
out vec4 o_color;

void main() {
    vec3 n = normalize(v_normal);
    vec3 c = u_lighting.ambient;
    for (int i = 0; i < MAX_LIGHTS; i++) {
        if (i >= u_lighting.count)
            break;
        vec3 d = u_lighting.lights[i].position - v_worldPos;
        float dist = length(d);
        Range r = u_lighting.lights[i].range;
        float att = 1.0 - smoothstep(r.start, r.end, dist);
        c += u_lighting.lights[i].color * max(dot(n, d / dist), 0.0) * att;
    }
    o_color = vec4(texture(u_albedo, v_uv).rgb * c, 1.0);
}
