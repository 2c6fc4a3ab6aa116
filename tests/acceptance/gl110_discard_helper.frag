// exercises: GLSL 1.10 discard inside a helper function called from main (a clip-plane test on an interpolated position), the texture read before the call, a void function that may not return to its caller
#version 110

uniform sampler2D tex;
uniform vec4 clipPlane;

varying vec3 position;
varying vec2 uv;

void clipAgainst(vec4 plane, vec3 p)
{
    if (dot(vec4(p, 1.0), plane - vec4(0.5, 0.5, 0.5, 0.2)) < -0.05)
        discard;
}

void main()
{
    vec4 c = texture2D(tex, uv);
    clipAgainst(clipPlane, position);
    gl_FragColor = vec4(c.rgb, 1.0);
}
