// exercises: GLSL 1.50 sepia tone with a mat3 colour matrix (matrix * vector), grain-free vignette with smoothstep on distance, mix with a uniform amount, a scan-line term with sin on a small argument
#version 150

uniform sampler2D scene;
uniform float amount;

in vec2 uv;
out vec4 fragColor;

const mat3 SEPIA = mat3(0.393, 0.349, 0.272,
                        0.769, 0.686, 0.534,
                        0.189, 0.168, 0.131);

void main()
{
    vec3 c = texture(scene, uv).rgb;
    vec3 s = SEPIA * c;
    c = mix(c, s, amount);
    float v = 1.0 - smoothstep(0.25, 0.8, distance(uv, vec2(0.5)));
    float scan = 0.9 + 0.1 * sin(uv.y * 40.0);
    fragColor = vec4(clamp(c * v * scan, 0.0, 1.0), 1.0);
}
