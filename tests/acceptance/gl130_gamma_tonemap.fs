// exercises: .fs extension, #version 130, full-screen post-process: Reinhard tone map and gamma correction with pow
#version 130

uniform sampler2D hdrBuffer;
uniform float exposure;
uniform float gamma;

in vec2 texCoords;

out vec4 fragColor;

void main()
{
    vec3 hdr = texture(hdrBuffer, texCoords).rgb;
    vec3 mapped = vec3(1.0) - exp(-hdr * exposure);
    mapped = pow(mapped, vec3(1.0 / gamma));
    fragColor = vec4(mapped, 1.0);
}
