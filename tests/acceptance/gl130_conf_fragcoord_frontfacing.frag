// exercises: GLSL 1.30 fragment built-in inputs gl_FragCoord (window coordinates at pixel centres, .z depth and .w as 1/w) and gl_FrontFacing (the plane faces the camera), a checkerboard from gl_FragCoord.xy in 8-pixel cells with the cell index from integer division
#version 130

in vec2 uv;
out vec4 fragColor;

void main()
{
    ivec2 cell = ivec2(gl_FragCoord.xy) / 8;
    float checker = float((cell.x + cell.y) - ((cell.x + cell.y) / 2) * 2);
    vec2 centre = fract(gl_FragCoord.xy);           // 0.5 at pixel centres
    vec3 col = mix(vec3(0.2, 0.25, 0.3), vec3(0.7, 0.6, 0.4), checker);
    col.b += 0.2 * gl_FragCoord.z + 0.1 * gl_FragCoord.w;
    col.g += centre.x * 0.2 * uv.y;
    if (!gl_FrontFacing)
        col = col.bgr;
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
