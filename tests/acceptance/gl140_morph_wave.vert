// exercises: GLSL 1.40 morph-target blend with mix() between the rest position and a bulged target, a travelling wave from a uniform time with small sin/cos arguments, normal re-derived from the wave's analytic derivative
#version 140

uniform mat4 modelViewProjection;
uniform float morph;
uniform float time;

in vec3 position;
in vec3 normal;

out vec3 waveNormal;
out float crest;

void main()
{
    vec3 target = position * vec3(1.1, 0.9, 1.0) + normal * 0.1 * (1.0 - dot(position.xy, position.xy));
    vec3 p = mix(position, target, morph);
    float t = mod(time, 6.2831853);
    float phase = p.x * 3.0 + t;
    p.z += 0.05 * sin(phase);
    float dzdx = 0.15 * cos(phase);
    waveNormal = normalize(vec3(-dzdx, 0.0, 1.0));
    crest = 0.5 + 0.5 * sin(phase);
    gl_Position = modelViewProjection * vec4(p, 1.0);
}
