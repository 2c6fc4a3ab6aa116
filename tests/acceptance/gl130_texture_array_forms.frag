// exercises: GLSL 1.30 sampler2DArray lookups texture(vec3) per layer, textureLod, textureOffset, texelFetch with an ivec3, textureSize returning ivec3, and sampler2DArrayShadow texture(vec4)
#version 130

uniform sampler2DArray layers;
uniform sampler2DArrayShadow layerShadows;
uniform float blend;

in vec2 uv;
in float depth;
out vec4 fragColor;

void main()
{
    ivec3 size = textureSize(layers, 0);
    vec4 l0 = texture(layers, vec3(uv, 0.0));
    vec4 l1 = textureLod(layers, vec3(uv, 1.0), 0.0);
    vec4 lo = textureOffset(layers, vec3(uv, 1.0), ivec2(2, 0));
    ivec3 t = ivec3(clamp(ivec2(uv * vec2(size.xy)), ivec2(0), size.xy - 1), 0);
    vec4 fetched = texelFetch(layers, t, 0);
    float lit = texture(layerShadows, vec4(uv, 1.0, 0.3 + 0.4 * depth));
    vec3 c = mix(l0.rgb, l1.rgb, blend) * 0.6 + lo.rgb * 0.2 + fetched.rgb * 0.2;
    c *= 0.5 + 0.5 * lit;
    c.b += 0.05 * float(size.z);
    fragColor = vec4(c, 1.0);
}
