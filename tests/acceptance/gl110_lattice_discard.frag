// exercises: GLSL 1.10 the Orange Book lattice: discard where both fract() coordinates fall inside the hole (a see-through grid), lighting from a varying, the discard after the only computation that needs it
#version 110

uniform vec2 scale;
uniform vec2 threshold;

varying vec2 uv;
varying float lightIntensity;

void main()
{
    vec2 ss = fract(uv * (4.0 + scale * 4.0));
    vec2 t = threshold * 0.3 + 0.4;
    if (ss.x > t.x && ss.y > t.y)
        discard;
    gl_FragColor = vec4(vec3(0.9, 0.7, 0.3) * (0.3 + 0.7 * lightIntensity), 1.0);
}
