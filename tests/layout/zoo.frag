#version 330
// The layout zoo: a uniform of every std140 shape effectc-build must mirror in Rust — scalars
// packed into a vec3's last word, bool and bvec stored as uint, padded scalar arrays, matrices
// with padded columns, arrays of matrices, and structs (nested, in an array) flattened.
struct Attenuation {
    float constant;
    vec3 coefficients;
};
struct Light {
    vec3 position;
    Attenuation attenuation;
    vec2 cone;
    vec3 color;
};
uniform Light lights[2];
uniform mat2x3 skew;
uniform float weights[3];
uniform mat3 frames[2];
uniform bvec2 toggles;
uniform uvec3 counts;
uniform mat4x3 affine;
uniform ivec2 offsets;
uniform bool enabled;
uniform vec3 tint;
uniform int mode;
uniform mat3 normalMatrix;
uniform vec4 bools[2];
in vec2 uv;
out vec4 color;
void main()
{
    vec3 c = tint;
    for (int i = 0; i < 2; i++) {
        float d = length(lights[i].position - vec3(uv, 0.0));
        float a = lights[i].attenuation.constant + dot(lights[i].attenuation.coefficients, vec3(1.0, d, d * d));
        c += lights[i].color * smoothstep(lights[i].cone.x, lights[i].cone.y, d) / max(a, 1e-3);
    }
    c += skew * uv + vec3(weights[0], weights[1], weights[2]);
    c += frames[0] * c + frames[1][2] + normalMatrix * c;
    c += affine * vec4(uv, 0.0, 1.0);
    if (toggles.x && enabled) c *= float(counts.y);
    if (toggles.y) c += vec3(float(offsets.x), float(offsets.y), float(mode));
    color = vec4(c, 1.0) + bools[1];
}
