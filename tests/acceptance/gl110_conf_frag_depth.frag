// exercises: GLSL 1.10 writing gl_FragDepth (here the incoming gl_FragCoord.z, so the depth test result does not change) next to gl_FragColor, reading gl_FragCoord.z
#version 110

uniform sampler2D tex;
varying vec2 uv;

void main()
{
    vec4 t = texture2D(tex, uv);
    gl_FragDepth = gl_FragCoord.z;
    gl_FragColor = vec4(t.rgb * 0.8 + vec3(0.2 * uv.x), 1.0);
}
