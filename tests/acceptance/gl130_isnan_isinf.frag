// exercises: GLSL 1.30 isnan/isinf guarding a tone-mapping pass (HDR buffers can hold NaN or Inf after a bad blend), bvec3 from isnan with any(), textureSize on an HDR sampler2D
#version 130

uniform sampler2D hdrBuffer;
uniform float exposure;

in vec2 texCoord;
out vec4 fragColor;

void main()
{
    vec3 hdr = texture(hdrBuffer, texCoord).rgb;
    if (any(isnan(hdr)))
        hdr = vec3(0.0);
    if (any(isinf(hdr)))
        hdr = vec3(64.0);

    float avg = texture(hdrBuffer, vec2(0.5), 10.0).r;
    float adapted = exposure / max(avg, 0.0001);
    if (isnan(adapted) || isinf(adapted))
        adapted = exposure;

    vec2 size = vec2(textureSize(hdrBuffer, 0));
    float vignette = 1.0 - 0.3 * length((texCoord - 0.5) * size / size.y);
    vec3 mapped = vec3(1.0) - exp(-hdr * adapted);
    fragColor = vec4(pow(mapped, vec3(1.0 / 2.2)) * vignette, 1.0);
}
