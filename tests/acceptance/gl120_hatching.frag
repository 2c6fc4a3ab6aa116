// exercises: GLSL 1.20 pencil hatching: three hatch layers from a texture at rotated and scaled coordinates (mat2 rotations), weights chosen by brightness with smoothstep, clamp of a weighted sum
#version 120

uniform sampler2D hatchTex;
uniform vec3 lightDir;

varying vec2 uv;
varying vec3 normal;

void main()
{
    vec3 n = normalize(normal + vec3(0.0, 0.0, 0.7));
    float b = max(dot(n, normalize(lightDir + vec3(0.0, 0.5, 1.0))), 0.0);
    mat2 r1 = mat2(0.7071, 0.7071, -0.7071, 0.7071);
    mat2 r2 = mat2(0.7071, -0.7071, 0.7071, 0.7071);
    float h0 = texture2D(hatchTex, uv * 1.3).r;
    float h1 = texture2D(hatchTex, r1 * uv * 1.1).g;
    float h2 = texture2D(hatchTex, r2 * uv * 0.9).b;
    float w1 = 1.0 - smoothstep(0.3, 0.7, b);
    float w2 = 1.0 - smoothstep(0.1, 0.4, b);
    float ink = clamp(0.6 * (1.0 - h0) + w1 * (1.0 - h1) + w2 * (1.0 - h2), 0.0, 1.0);
    gl_FragColor = vec4(vec3(0.95, 0.92, 0.85) * (1.0 - 0.8 * ink), 1.0);
}
