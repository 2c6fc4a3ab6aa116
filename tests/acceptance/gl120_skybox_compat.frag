// exercises: GLSL 1.20 textureCube of gl_TexCoord[0].stp for a sky, a horizon gradient from the direction's y
#version 120

uniform samplerCube sky;

void main()
{
    vec3 dir = gl_TexCoord[0].stp;
    vec3 c = textureCube(sky, dir).rgb;
    float horizon = smoothstep(-0.6, 0.6, dir.y);
    gl_FragColor = vec4(c * (0.7 + 0.3 * horizon), 1.0);
}
