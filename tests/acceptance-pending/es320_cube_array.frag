#version 320 es
// exercises: ESSL 3.20 samplerCubeArray: texture(samplerCubeArray, vec4(dir, layer)) and textureLod, blend of two probe layers, precision mediump samplerCubeArray
// pending: E0010 GLSL syntax error: unexpected identifier `samplerCubeArray`, expected a type name
precision mediump float;
precision mediump samplerCubeArray;

uniform samplerCubeArray u_probes;
uniform float u_blend;

in vec3 v_normal;
out vec4 o_color;

void main() {
    vec3 d = normalize(v_normal + vec3(0.0, 0.0, 1e-3));
    vec3 a = texture(u_probes, vec4(d, 0.0)).rgb;
    vec3 b = textureLod(u_probes, vec4(d, 1.0), 1.0).rgb;
    o_color = vec4(mix(a, b, u_blend), 1.0);
}
