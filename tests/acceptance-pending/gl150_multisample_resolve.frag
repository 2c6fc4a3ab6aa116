// exercises: GLSL 1.50 sampler2DMS custom resolve: texelFetch(sampler2DMS, ivec2, sample) over a constant sample count, textureSize of a multisample texture, tone-mapped average
// pending: E0206 sampler2DMS is not supported: effects sample sampler2D and samplerCube
#version 150

uniform sampler2DMS msColor;

in vec2 uv;
out vec4 fragColor;

void main()
{
    ivec2 size = textureSize(msColor);
    ivec2 p = clamp(ivec2(uv * vec2(size)), ivec2(0), size - 1);
    vec3 sum = vec3(0.0);
    for (int s = 0; s < 4; s++) {
        vec3 c = texelFetch(msColor, p, s).rgb;
        sum += c / (1.0 + c);
    }
    fragColor = vec4(sum / 4.0, 1.0);
}
