// exercises: GLSL 1.20 outerProduct(vec3, vec3) building a mat3 (a rank-one colour transform), outerProduct(vec2, vec3) giving a mat3x2, and their products with vectors
// pending: E0301 outerProduct(vec2, vec3) (a mat3x2) comes out with the wrong matrix type: naga: The type of [30] doesn't match the type stored in [31]
#version 120

uniform vec3 axis;

varying vec3 color;
varying vec2 uv;

void main()
{
    vec3 a = normalize(axis + vec3(0.1, 0.2, 0.3));
    mat3 projector = outerProduct(a, a);                 // projects onto the axis
    vec3 along = projector * color;
    vec3 across = color - along;
    mat3x2 m = outerProduct(uv, vec3(0.3, 0.5, 0.2));    // 3 columns of 2
    vec2 q = m * color;
    gl_FragColor = vec4(clamp(along * 0.8 + across * 0.4 + vec3(q * 0.3, 0.0), 0.0, 1.0), 1.0);
}
