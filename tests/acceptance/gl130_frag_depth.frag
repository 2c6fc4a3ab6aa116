// exercises: GLSL 1.30 gl_FragDepth written from a computed depth (an impostor sphere on a quad), gl_FragCoord.z read, sphere normal from the quad coordinates, discard-free edge (depth pushed back outside)
#version 130

uniform vec3 sphereColor;

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec2 p = uv * 2.0 - 1.0;
    float r2 = dot(p, p);
    float inside = 1.0 - smoothstep(0.8, 0.9, r2);
    float z = sqrt(max(1.0 - r2, 0.0));
    vec3 n = vec3(p, z);
    float ndotl = max(dot(n, normalize(vec3(0.4, 0.5, 0.8))), 0.0);
    gl_FragDepth = mix(gl_FragCoord.z, clamp(0.5 - 0.25 * z, 0.0, 1.0), inside);
    vec3 c = mix(vec3(0.1, 0.1, 0.15), sphereColor * (0.15 + 0.85 * ndotl), inside);
    fragColor = vec4(c, 1.0);
}
