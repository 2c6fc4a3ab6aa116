// exercises: GLSL 1.10 the signs of dFdx and dFdy: window x grows to the right and window y grows upwards (GL's lower-left origin), so the derivatives of gl_FragCoord.xy are +1 and of a varying they carry its direction on screen; signs mapped to colour without abs()
#version 110

varying vec2 uv;

void main()
{
    vec2 dx = dFdx(gl_FragCoord.xy);        // (1, 0)
    vec2 dy = dFdy(gl_FragCoord.xy);        // (0, 1)
    float sx = dFdx(uv.x + uv.y);
    float sy = dFdy(uv.x - uv.y);
    vec3 col = vec3(0.5 + 0.25 * dx.x + 0.1 * dy.x,
                    0.5 + 0.25 * dy.y + 0.1 * dx.y,
                    0.5 + 10.0 * sx + 10.0 * sy);
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
