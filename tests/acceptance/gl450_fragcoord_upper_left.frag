// exercises: #version 450 core gl_FragCoord redeclared with layout(origin_upper_left, pixel_center_integer), a screen-space gradient and checker computed from it
#version 450 core
layout(origin_upper_left, pixel_center_integer) in vec4 gl_FragCoord;
uniform sampler2D baseMap;
layout(location = 0) in vec2 vUv;
out vec4 FragColor;

void main()
{
    vec2 p = gl_FragCoord.xy / 48.0;
    ivec2 cell = ivec2(gl_FragCoord.xy) / 6;
    float checker = float((cell.x + cell.y) & 1);
    vec3 c = texture(baseMap, vUv).rgb;
    FragColor = vec4(mix(c, vec3(p, checker), 0.4), 1.0);
}
