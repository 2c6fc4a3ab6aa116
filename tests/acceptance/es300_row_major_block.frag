#version 300 es
// exercises: ESSL 3.00 uniform block layout qualifiers: layout(std140, row_major) block with a column_major member override, layout(shared) and layout(packed) blocks, mat3/mat4 members multiplied from both sides, zero-safe fallbacks so a zero-filled block still draws
precision highp float;

layout(std140, row_major) uniform Grading {
    mat4 colorMatrix;                    // row-major storage
    layout(column_major) mat4 hueMatrix; // member override
    vec4 lift;
} grading;

layout(shared) uniform SharedParams {
    vec4 gain;
};

layout(packed) uniform PackedParams {
    float strength;
};

uniform sampler2D u_scene;

in vec2 v_uv;
out vec4 o_color;

void main() {
    vec4 c = vec4(texture(u_scene, v_uv).rgb, 1.0);
    mat4 cm = grading.colorMatrix;
    mat4 hm = grading.hueMatrix;
    float useCm = step(1e-6, abs(cm[0][0]) + abs(cm[1][1]));
    float useHm = step(1e-6, abs(hm[0][0]) + abs(hm[1][1]));
    vec4 graded = mix(c, cm * c, useCm);
    graded = mix(graded, graded * hm, useHm);
    graded.rgb += grading.lift.rgb * 0.1;
    graded.rgb *= 1.0 + 0.2 * gain.rgb;
    o_color = vec4(clamp(mix(c.rgb, graded.rgb, 0.5 + 0.5 * clamp(strength, 0.0, 1.0)), 0.0, 1.0), 1.0);
}
