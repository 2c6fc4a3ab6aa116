// exercises: GLSL 1.50 block-level layout qualifiers: layout(std140, row_major) on a block (inherited by its matrices), a member overriding it with column_major, a file-scope default `layout(std140) uniform;`, a shared-layout block, a block instance name, zeroed members guarded by constants
// pending: E0300 GLSL error: Unexpected qualifier (file-scope default layout(std140) uniform;)
#version 150

layout(std140) uniform;

layout(std140, row_major) uniform Transforms {
    mat4 uvMatrix;
    layout(column_major) mat4 colorMatrix;
    vec4 bias;
} xf;

layout(shared) uniform Params {
    float strength;
    vec2 center;
};

uniform sampler2D image;

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec2 p = (xf.uvMatrix * vec4(uv, 0.0, 1.0)).xy;
    p = mix(uv, p, 0.5);
    vec3 c = texture(image, p).rgb;
    vec3 graded = (xf.colorMatrix * vec4(c, 1.0)).rgb + xf.bias.rgb;
    c = mix(c, graded, 0.5);
    float d = distance(uv, center + 0.25);
    c *= 1.0 - 0.5 * smoothstep(0.2, 0.9, d) * (strength + 0.5);
    fragColor = vec4(c, 1.0);
}
