// exercises: GLSL 1.50 point-sprite fragment stage: gl_PointCoord for a round, soft particle (discard outside the disc), texture() on the sprite coordinate
// pending: E0900 internal error: naga could not write WGSL: Unsupported builtin value: PointCoord
#version 150

uniform sampler2D sprite;

in vec4 particleColor;
out vec4 fragColor;

void main()
{
    vec2 p = gl_PointCoord * 2.0 - 1.0;
    float r2 = dot(p, p);
    if (r2 > 1.0)
        discard;
    vec4 t = texture(sprite, gl_PointCoord);
    fragColor = vec4(t.rgb * particleColor.rgb * (1.0 - r2), 1.0);
}
