// exercises: GLSL 1.10 dFdx, dFdy and fwidth on varyings in uniform control flow: an anti-aliased grid line width and a screen-space normal from position derivatives
#version 110

uniform float lineWidth;

varying vec2 uv;
varying vec3 position;

void main()
{
    vec2 g = uv * 4.0;
    vec2 w = fwidth(g) * (1.0 + lineWidth);
    vec2 f = abs(fract(g - 0.5) - 0.5);
    vec2 line = 1.0 - smoothstep(w * 0.5, w * 1.5, f);
    float grid = max(line.x, line.y);

    vec3 dx = dFdx(position);
    vec3 dy = dFdy(position);
    vec3 n = cross(dx, dy);
    float shade = 0.5 + 0.5 * clamp(n.z * 4000.0, -1.0, 1.0);

    gl_FragColor = vec4(mix(vec3(0.2, 0.3, 0.4) * (0.7 + 0.3 * shade), vec3(0.9, 0.85, 0.6), grid), 1.0);
}
