#version 300 es
// exercises: ESSL 3.00 core derivatives in uniform control flow: dFdx, dFdy, fwidth on float, vec2 and vec3; flat shading from screen-space position derivatives, anti-aliased grid lines from fwidth, bump from height-map derivatives (no W0030)
precision highp float;

uniform sampler2D u_height;
uniform float u_gridScale;

in vec3 v_viewPos;
in vec2 v_uv;
out vec4 o_color;

void main() {
    vec3 faceN = normalize(cross(dFdx(v_viewPos), dFdy(v_viewPos)) + vec3(0.0, 0.0, 1e-6));
    float h = texture(u_height, v_uv).r;
    vec2 dh = vec2(dFdx(h), dFdy(h));
    vec3 bumped = normalize(faceN + vec3(-dh * 4.0, 0.0));
    vec2 g = v_uv * (4.0 + 8.0 * u_gridScale);
    vec2 w = fwidth(g);
    vec2 line = smoothstep(vec2(0.0), w * 1.5, abs(fract(g - 0.5) - 0.5));
    float grid = 1.0 - min(line.x, line.y);
    vec3 fw = fwidth(v_viewPos);
    float light = 0.3 + 0.7 * max(dot(bumped, normalize(vec3(0.3, 0.4, 1.0))), 0.0);
    vec3 c = vec3(0.7, 0.6, 0.5) * light + vec3(grid * 0.3) + fw * 0.0;
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
