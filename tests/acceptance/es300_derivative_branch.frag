#version 300 es
// exercises: ESSL 3.00 dFdx/dFdy inside a branch on a texture alpha read (flat facet normals only for masked pixels: divergent, W0030), texture() in the same branch, highp/mediump precision
precision highp float;

in vec3 v_viewPos;
in vec3 v_normal;
in vec2 v_uv;

uniform sampler2D u_albedo;
uniform sampler2D u_facetMask;
uniform vec3 u_lightDir;

out vec4 o_color;

void main() {
    vec3 n = normalize(v_normal);
    vec3 albedo = vec3(0.8);
    float facet = texture(u_facetMask, v_uv).a;
    if (facet > 0.5) {
        n = normalize(cross(dFdx(v_viewPos), dFdy(v_viewPos)));
        albedo = texture(u_albedo, v_uv).rgb;
    }
    float d = max(dot(n, normalize(u_lightDir)), 0.0);
    o_color = vec4(albedo * (0.2 + 0.8 * d), 1.0);
}
