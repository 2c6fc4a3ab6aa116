#version 310 es
// exercises: ESSL 3.10 shader storage block (layout(std430, binding = 0) readonly buffer) with a runtime-sized array of structs and .length(), looped over lights
// pending: E0205 storage buffers are not part of classic effects
precision highp float;

struct PointLight { vec4 position; vec4 color; };

layout(std430, binding = 0) readonly buffer Lights {
    PointLight lights[];
};

in vec3 v_worldPos;
in vec3 v_normal;
out vec4 o_color;

void main() {
    vec3 n = normalize(v_normal);
    vec3 c = vec3(0.05);
    for (int i = 0; i < lights.length(); i++) {
        vec3 l = lights[i].position.xyz - v_worldPos;
        c += lights[i].color.rgb * max(dot(n, normalize(l)), 0.0) / (1.0 + dot(l, l));
    }
    o_color = vec4(c, 1.0);
}
