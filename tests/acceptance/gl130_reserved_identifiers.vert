// exercises: GLSL 1.30 vertex shader with sample, patch, precise and buffer as identifiers (keywords only from 4.00/4.30), a struct member named sample, a wind-sway foliage displacement
#version 130

uniform mat4 mvp;
uniform float time;
uniform vec2 buffer; // wind direction

in vec3 position;
in vec2 texCoord;
in float patch;       // per-vertex sway weight

out vec2 uv;

struct Wind {
    float sample;
    float precise;
};

Wind gust(float t)
{
    Wind w;
    w.sample = sin(t * 1.7) * 0.5 + 0.5;
    w.precise = cos(t * 0.9);
    return w;
}

void main()
{
    Wind w = gust(time + position.x * 0.3);
    vec3 p = position;
    p.xz += buffer * patch * (w.sample + 0.25 * w.precise);
    uv = texCoord;
    gl_Position = mvp * vec4(p, 1.0);
}
