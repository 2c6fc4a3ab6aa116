// exercises: GLSL 1.50 sampler2DArray layer selection: texture() rounds the layer coordinate to the nearest integer (0.3 -> layer 0, 0.7 -> layer 1) and clamps it to the layer range (-0.4 -> 0, 1.6 -> 1), with the layer coordinate computed from the inputs
#version 150

uniform sampler2DArray layers;
in vec2 uv;
out vec4 fragColor;

void main()
{
    float band = uv.x * 3.0 - 0.9;          // -0.75 .. 1.95: crosses 0.5 and 1.5
    vec4 a = texture(layers, vec3(uv, band));
    vec4 b = texture(layers, vec3(uv, 0.3));
    vec4 c = texture(layers, vec3(uv, 0.7));
    vec4 d = texture(layers, vec3(uv, -0.4));
    vec4 e = texture(layers, vec3(uv, 1.6));
    vec3 col = a.rgb * 0.6 + (b.rgb - d.rgb) + (c.rgb - e.rgb) + vec3(b.r, c.g, e.b) * 0.4;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
