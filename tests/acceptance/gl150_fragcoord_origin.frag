// exercises: GLSL 1.50 gl_FragCoord redeclared with layout(origin_upper_left): window-space y measured from the top, .xy as pixel coordinates with half-pixel centres, .z depth, .w 1/w; a screen-space dither-free stripe pattern
#version 150

layout(origin_upper_left) in vec4 gl_FragCoord;

uniform vec2 resolution;

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec2 p = gl_FragCoord.xy / resolution;          // (0, 0) at the top-left
    float stripes = 0.5 + 0.5 * sin(gl_FragCoord.y * 0.6);
    vec3 c = vec3(p.x, p.y, stripes * 0.5);
    c += 0.2 * vec3(gl_FragCoord.z, gl_FragCoord.w * 0.5, uv.x);
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
