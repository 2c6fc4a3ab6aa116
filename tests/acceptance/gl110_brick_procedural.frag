// exercises: GLSL 1.10 procedural brick (after the Orange Book's brick shader): fract, step-free mortar with smoothstep edges, mod-based row offset via floor, mix of brick and mortar colours, a lighting intensity varying
#version 110

uniform vec3 brickColor;
uniform vec3 mortarColor;
uniform vec2 brickSize;
uniform vec2 brickPct;

varying vec2 mcPosition;
varying float lightIntensity;

void main()
{
    vec2 size = brickSize * 0.5 + 0.2;
    vec2 position = mcPosition / size;
    if (fract(position.y * 0.5) > 0.5)
        position.x += 0.5;                     // offset every other row
    position = fract(position);

    vec2 pct = brickPct * 0.2 + 0.75;
    vec2 aa = vec2(0.04);
    vec2 useBrick = 1.0 - smoothstep(pct - aa, pct + aa, position);
    vec3 color = mix(mortarColor, brickColor, useBrick.x * useBrick.y);
    gl_FragColor = vec4(color * (0.4 + 0.6 * lightIntensity), 1.0);
}
