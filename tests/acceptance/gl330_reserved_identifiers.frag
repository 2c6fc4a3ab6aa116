// exercises: GLSL 3.30 core `sample`, `patch`, `precise`, `subroutine` and `buffer` as identifiers (keywords from 4.00 and 4.30), a struct named patch, a G-buffer resolve with texture()
#version 330 core
uniform sampler2D buffer;
uniform float subroutine; // exposure

in vec2 uv;
out vec4 fragColor;

struct patch {
    vec3 color;
    float weight;
};

patch sample(vec2 at)
{
    vec4 t = texture(buffer, at);
    return patch(t.rgb, t.a);
}

void main()
{
    patch p = sample(uv);
    float precise = p.weight > 0.0 ? 1.0 / p.weight : 0.0;
    fragColor = vec4(p.color * precise * subroutine, 1.0);
}
