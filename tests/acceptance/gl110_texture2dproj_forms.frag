// exercises: GLSL 1.10 texture2DProj with a vec3 coordinate (divides by .z) and with a vec4 coordinate (divides by .w, ignores .z), and both bias overloads, for a slide-projector decal
#version 110

uniform sampler2D slide;
uniform sampler2D base;

varying vec2 uv;
varying vec4 projCoord;

void main()
{
    vec3 p3 = vec3(uv * 1.5, 1.5);                          // divides back to uv
    vec4 p4 = vec4(projCoord.xy, 0.7, 1.0 + projCoord.w * 0.5);
    vec4 a = texture2DProj(base, p3);
    vec4 b = texture2DProj(slide, p4);
    vec4 c = texture2DProj(slide, p3, 0.5);
    vec4 d = texture2DProj(base, p4, 0.25);
    gl_FragColor = vec4(a.rgb * 0.4 + b.rgb * 0.3 + c.rgb * 0.2 + d.rgb * 0.1, 1.0);
}
