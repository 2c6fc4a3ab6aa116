#version 150
in vec2 uv;
out vec4 color;
uniform sampler2D image;

void main()
{
    float d = 0.0;
    while (d < uv.x) {
        d += texture(image, uv * d).r;
    }
    color = vec4(d);
}
