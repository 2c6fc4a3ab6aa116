// exercises: GLSL 1.10 gl_FragDepth written from gl_FragCoord.z with an offset (a depth sprite), gl_FragColor
#version 110

uniform sampler2D sprite;

varying vec2 uv;

void main()
{
    vec4 c = texture2D(sprite, uv);
    gl_FragDepth = clamp(gl_FragCoord.z - 0.01 * c.r, 0.0, 1.0);
    gl_FragColor = vec4(c.rgb, 1.0);
}
