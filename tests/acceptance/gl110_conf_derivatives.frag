// exercises: GLSL 1.10 dFdx, dFdy and fwidth with every genType overload (float, vec2, vec3, vec4) in uniform control flow only, derivatives of linear and quadratic functions of the varyings, an anti-aliased grid line whose width comes from fwidth
#version 110

varying vec2 uv;

void main()
{
    float q = uv.x * uv.x + uv.y;
    float dx1 = dFdx(q);
    vec2 dx2 = dFdx(uv);
    vec3 dy3 = dFdy(vec3(uv, q));
    vec4 dy4 = dFdy(vec4(uv, uv * uv));
    float w1 = fwidth(q);
    vec2 w2 = fwidth(uv * 4.0);
    vec3 w3 = fwidth(vec3(uv, q) * 2.0);
    vec4 w4 = fwidth(vec4(uv, -uv));
    // the grid: distance to the nearest line in units of a pixel
    vec2 g = abs(fract(uv * 4.0 - 0.5) - 0.5) / max(w2, vec2(1e-4));
    float line = 1.0 - clamp(min(g.x, g.y), 0.0, 1.0);
    vec3 col = vec3(0.2, 0.3, 0.4);
    col.r += 10.0 * abs(dx1) + 10.0 * length(dx2);
    col.g += 10.0 * length(dy3) + 5.0 * length(dy4);
    col.b += 5.0 * (w1 + w3.z + w4.x);
    col = mix(col, vec3(1.0), line * 0.6);
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
