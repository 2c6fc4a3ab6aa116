// exercises: #version 330 core floatBitsToUint/floatBitsToInt/uintBitsToFloat/intBitsToFloat on vec3, exponent bits shifted and masked (>>, &, +), sign bit cleared with an int mask, uvec3/ivec3 arithmetic, texture() albedo
#version 330 core
uniform sampler2D albedoMap;
uniform float blend;

in vec2 vUv;
in vec3 vTint;
out vec4 FragColor;

void main()
{
    vec3 c = texture(albedoMap, vUv).rgb * 0.5 + 0.25;     // in [0.25, 0.75]
    uvec3 bits = floatBitsToUint(c);
    vec3 doubled = uintBitsToFloat(bits + uvec3(1u << 23));  // exponent + 1: c * 2
    ivec3 negBits = floatBitsToInt(-vTint - 0.1);
    vec3 magnitude = intBitsToFloat(negBits & 0x7FFFFFFF);  // |-(vTint + 0.1)|
    ivec3 exponent = ((floatBitsToInt(c) >> 23) & 255) - 127; // -2 or -1
    float e = float(exponent.r + exponent.g + exponent.b + 6) / 6.0;
    vec3 color = mix(doubled * 0.5, magnitude * 0.8, blend * 0.5) + vec3(e * 0.1);
    FragColor = vec4(color, 1.0);
}
