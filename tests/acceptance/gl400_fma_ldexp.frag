// exercises: #version 400 core fma() on float and vec3 operands, ldexp() with an ivec3 exponent from floor(log2()), the mantissa rebuilt by division (frexp done by hand), vec3(ivec3) conversion, layout(location = 0) out
#version 400 core
uniform sampler2D albedoMap;
uniform float exposure;

in vec2 vUv;
in vec3 vTint;
layout(location = 0) out vec4 fragColor;

void main()
{
    vec3 c = texture(albedoMap, vUv).rgb * 3.0 + 0.3;
    ivec3 e = ivec3(floor(log2(c))) + 1;           // c = m * 2^e with m in [0.5, 1)
    vec3 m = c / exp2(vec3(e));
    vec3 rebuilt = ldexp(m, e - ivec3(2));         // c / 4
    float bias = fma(exposure, vTint.r, 0.125);
    vec3 lit = fma(rebuilt, vTint + 0.2, vec3(bias * 0.25));
    vec3 octave = vec3(e + 1) * 0.05;
    fragColor = vec4(lit + octave * smoothstep(0.2, 0.8, vUv.x), 1.0);
}
