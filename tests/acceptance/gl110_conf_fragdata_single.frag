// exercises: GLSL 1.10 writing the colour through gl_FragData[0] instead of gl_FragColor (one draw buffer), a constant index, every component of the output written
#version 110

uniform sampler2D tex;
varying vec2 uv;

void main()
{
    vec4 t = texture2D(tex, uv);
    gl_FragData[0] = vec4(t.rgb * 0.7 + vec3(uv.x, 0.0, uv.y) * 0.3, 1.0);
}
