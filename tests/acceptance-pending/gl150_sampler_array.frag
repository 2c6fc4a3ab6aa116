// exercises: GLSL 1.50 an array of samplers (`uniform sampler2D layers[3];`) indexed by constant integer expressions (1.50 allows no other index), splat weights from a mask texture
// pending: E0207 arrays of samplers are not supported: declare one sampler per texture unit
#version 150

uniform sampler2D layers[3];
uniform sampler2D mask;

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 w = texture(mask, uv).rgb + 0.05;
    w /= w.r + w.g + w.b;
    const int ROCK = 2;
    vec3 c = texture(layers[0], uv).rgb * w[0]
           + texture(layers[1], uv * 2.0).rgb * w[1]
           + texture(layers[ROCK], uv * 3.0).rgb * w[ROCK];
    fragColor = vec4(c, 1.0);
}
