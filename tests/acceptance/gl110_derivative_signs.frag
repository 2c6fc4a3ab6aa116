// exercises: GLSL 1.10 the signs of dFdx and dFdy (window x grows rightward, y upward from the bottom-left origin) on a varying and on gl_FragCoord, scaled into colours, in uniform control flow
#version 110

varying vec2 uv;
varying float height;

void main()
{
    vec2 dx = dFdx(uv);
    vec2 dy = dFdy(uv);
    float hx = dFdx(height);
    float hy = dFdy(height);
    float fy = dFdy(gl_FragCoord.y);        // 1.0: one pixel per row, upward
    float fx = dFdx(gl_FragCoord.x);        // 1.0
    vec3 c = vec3(0.5) + vec3(dx.x + dy.x, dx.y + dy.y, hx - hy) * 8.0;
    c *= 0.5 + 0.25 * (fx + fy);
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
