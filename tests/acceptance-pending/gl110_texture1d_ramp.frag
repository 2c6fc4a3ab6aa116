// exercises: GLSL 1.10 sampler1D with texture1D as a colour ramp (toon lookup table) indexed by N.L, and texture1DProj
// pending: E0206 `sampler1D` is not supported: effects sample sampler2D and samplerCube
#version 110

uniform sampler1D ramp;
uniform vec3 lightDir;

varying vec3 normal;

void main()
{
    vec3 n = normalize(normal + vec3(0.0, 0.0, 0.8));
    float d = max(dot(n, normalize(lightDir + vec3(0.0, 0.0, 1.0))), 0.0);
    vec3 c = texture1D(ramp, d * 0.9 + 0.05).rgb;
    vec3 p = texture1DProj(ramp, vec2(d, 2.0)).rgb;
    gl_FragColor = vec4(c * 0.8 + p * 0.2, 1.0);
}
