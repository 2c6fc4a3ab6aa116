// exercises: #version 410 core matrixCompMult (component-wise matrix product) and outerProduct (vec3 x vec3 -> mat3, vec2 x vec3 -> mat3x2), a colour-mixing matrix built from them
// pending: E0300 GLSL error: Unknown function 'matrixCompMult' (outerProduct too)
#version 410 core
uniform sampler2D image;
uniform vec3 tint;
in vec2 vUv;
out vec4 FragColor;

void main()
{
    mat3 weights = outerProduct(tint + 0.2, vec3(0.5, 0.3, 0.2));
    mat3 mask = mat3(1.0, 0.2, 0.1, 0.2, 1.0, 0.2, 0.1, 0.2, 1.0);
    mat3 mixer = matrixCompMult(weights, mask) + mat3(0.5);
    mat3x2 skew = outerProduct(vec2(0.1, 0.2), vec3(1.0, 0.5, 0.25));
    vec3 c = texture(image, vUv).rgb;
    vec2 extra = skew * c;
    FragColor = vec4(mixer * c * 0.6 + vec3(extra, 0.0), 1.0);
}
