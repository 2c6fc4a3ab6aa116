// exercises: GLSL 1.20 sampler1D and sampler3D lookups: texture1D, texture1DProj (vec2 and vec4), texture3D, texture3DProj, a 1D ramp texture and a 3D noise-free volume sampled along the varyings
// pending: E0206 `sampler1D` is not supported: effects sample sampler2D and samplerCube (sampler3D likewise)
#version 120

uniform sampler1D ramp;
uniform sampler3D volume;
varying vec2 uv;

void main()
{
    vec4 a = texture1D(ramp, uv.x);
    vec4 b = texture1DProj(ramp, vec2(uv.y, 1.0));
    vec4 c = texture1DProj(ramp, vec4(uv.x * 0.5, 0.0, 0.0, 0.5));
    vec4 d = texture3D(volume, vec3(uv, 0.5));
    vec4 e = texture3DProj(volume, vec4(uv, 0.25, 1.0));
    gl_FragColor = vec4((a.rgb + b.rgb + c.rgb) * 0.2 + (d.rgb + e.rgb) * 0.2, 1.0);
}
