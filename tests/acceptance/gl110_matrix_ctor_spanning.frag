// exercises: GLSL 1.10 matrix constructors whose arguments span column boundaries (mat2(vec3, float), mat3(vec2, vec4, vec3), mat4 from vec3s and floats), consumed component by component in column-major order
#version 110

varying vec3 color;

void main()
{
    mat2 a = mat2(vec3(0.9, 0.1, 0.2), 0.8);                         // columns (0.9, 0.1) (0.2, 0.8)
    mat3 b = mat3(vec2(0.7, 0.1), vec4(0.1, 0.2, 0.6, 0.1), vec3(0.1, 0.1, 0.8));
    mat4 c = mat4(vec3(1.0, 0.0, 0.0), 0.0, vec3(0.0, 1.0, 0.0), 0.0,
                  vec3(0.0, 0.0, 1.0), 0.0, vec3(0.05, 0.1, 0.0), 1.0);
    vec2 p = a * color.xy;
    vec3 q = b * color;
    vec4 r = c * vec4(color, 1.0);
    gl_FragColor = vec4(clamp(0.3 * vec3(p, 0.5) + 0.4 * q + 0.3 * r.xyz, 0.0, 1.0), 1.0);
}
