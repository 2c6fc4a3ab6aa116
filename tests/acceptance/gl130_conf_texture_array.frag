// exercises: GLSL 1.30 sampler2DArray (core since 1.30) lookups: texture with the layer in z (rounded to the nearest layer), textureLod, textureOffset, texelFetch with an ivec3, textureSize returning ivec3 (width, height, layers), textureGrad; layers blended by position
#version 130

uniform sampler2DArray layers;
in vec2 uv;
out vec4 fragColor;

void main()
{
    ivec3 size = textureSize(layers, 0);
    vec4 a = texture(layers, vec3(uv, 0.0));
    vec4 b = texture(layers, vec3(uv, 1.0));
    vec4 c = textureLod(layers, vec3(uv.yx, 0.0), 1.0);
    vec4 d = textureOffset(layers, vec3(uv, 1.0), ivec2(2, 2));
    vec4 e = texelFetch(layers, ivec3(ivec2(uv * vec2(size.xy)), 1), 0);
    vec4 f = textureGrad(layers, vec3(uv, 0.0), vec2(0.02, 0.0), vec2(0.0, 0.02));
    vec3 col = mix(a.rgb, b.rgb, smoothstep(0.3, 0.7, uv.x)) * 0.5 + (c.rgb + d.rgb + e.rgb + f.rgb) * 0.125;
    col *= float(size.z) / 2.0;
    fragColor = vec4(col, 1.0);
}
