// exercises: GLSL 1.40 sampler2DArray with explicit LOD and gradients: textureLodOffset, textureGrad, textureGradOffset on vec3 (uv, layer) coordinates, a layer cross-fade selected by a uniform
#version 140

uniform sampler2DArray atlas;
uniform float layerBlend;

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec4 a = textureLodOffset(atlas, vec3(uv, 0.0), 1.0, ivec2(1, -1));
    vec4 b = textureGrad(atlas, vec3(uv, 1.0), vec2(0.03, 0.0), vec2(0.0, 0.01));
    vec4 c = textureGradOffset(atlas, vec3(uv * 1.5, 1.0), vec2(0.01, 0.0), vec2(0.0, 0.02), ivec2(-2, 0));
    fragColor = vec4(mix(a.rgb, b.rgb, layerBlend) * 0.8 + c.rgb * 0.2, 1.0);
}
