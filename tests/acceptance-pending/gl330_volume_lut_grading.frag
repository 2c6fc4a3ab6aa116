// exercises: #version 330 core a sampler3D colour-grading LUT (texture(sampler3D, vec3) with half-texel scale and bias), a sampler1D gradient ramp, textureSize on both
// pending: E0206 `sampler3D` and `sampler1D` are not supported: effects sample sampler2D and samplerCube
#version 330 core
uniform sampler2D scene;
uniform sampler3D gradingLut;
uniform sampler1D vignetteRamp;
in vec2 vUv;
out vec4 FragColor;

void main()
{
    vec3 c = texture(scene, vUv).rgb;
    float size = float(textureSize(gradingLut, 0).x);
    vec3 graded = texture(gradingLut, c * ((size - 1.0) / size) + 0.5 / size).rgb;
    float v = texture(vignetteRamp, length(vUv - 0.5) * 1.4).r;
    FragColor = vec4(graded * v, 1.0);
}
