// exercises: #version 400 core fma() on float and vec3 operands, frexp() with an ivec3 out exponent, ldexp() with an ivec3 exponent rebuilding a scaled value, vec3(ivec3) conversion, layout(location = 0) out
// pending: E0300 GLSL error: Unknown function 'frexp' (fma and ldexp alone compile)
#version 400 core
uniform sampler2D albedoMap;
uniform float exposure;

in vec2 vUv;
in vec3 vTint;
layout(location = 0) out vec4 fragColor;

void main()
{
    vec3 c = texture(albedoMap, vUv).rgb;
    ivec3 e;
    vec3 m = frexp(c * 3.0 + 0.3, e);       // c * 3 + 0.3 == m * 2^e, m in [0.5, 1)
    vec3 rebuilt = ldexp(m, e - ivec3(2));  // (c * 3 + 0.3) / 4
    float bias = fma(exposure, vTint.r, 0.125);
    vec3 lit = fma(rebuilt, vTint + 0.2, vec3(bias * 0.25));
    vec3 octave = vec3(e + 1) * 0.05;       // e is -1 .. 2
    fragColor = vec4(lit + octave * smoothstep(0.2, 0.8, vUv.x), 1.0);
}
