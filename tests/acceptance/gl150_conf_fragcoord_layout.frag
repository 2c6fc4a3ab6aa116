// exercises: GLSL 1.50 redeclaring gl_FragCoord with layout(origin_upper_left) (y measured from the top) and pixel_center_integer (centres at whole numbers), a stripe pattern from the redeclared coordinate that shows either convention
#version 150

layout(origin_upper_left, pixel_center_integer) in vec4 gl_FragCoord;

in vec2 uv;
out vec4 fragColor;

void main()
{
    float rows = floor(gl_FragCoord.y / 6.0);              // from the top row down
    float band = rows - 2.0 * floor(rows / 2.0);
    float centre = gl_FragCoord.x - floor(gl_FragCoord.x); // 0 at integer centres
    vec3 col = mix(vec3(0.2, 0.3, 0.5), vec3(0.8, 0.6, 0.3), band) + vec3(centre * 0.5, uv * 0.2);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
