// exercises: GLSL 1.10 gl_FrontFacing in a two-sided material (front: texture, back: tinted), a bool built-in used in a ?: selection and in an if
#version 110

uniform sampler2D frontTexture;
uniform vec3 backColor;

varying vec2 uv;
varying vec3 normal;

void main()
{
    vec3 front = texture2D(frontTexture, uv).rgb;
    vec3 n = normalize(normal + vec3(0.0, 0.0, 0.5));
    n = gl_FrontFacing ? n : -n;
    float light = 0.4 + 0.6 * max(n.z, 0.0);
    vec3 c = front * light;
    if (!gl_FrontFacing)
        c = backColor * light;
    gl_FragColor = vec4(c, 1.0);
}
