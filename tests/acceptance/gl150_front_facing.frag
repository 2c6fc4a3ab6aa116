// exercises: GLSL 1.50 gl_FrontFacing for two-sided lighting: the normal flipped on back faces, a back-face tint, gl_FragCoord.xy for a screen-space vignette
#version 150

uniform vec3 frontColor;
uniform vec3 backColor;
uniform vec2 resolution;

in vec3 normal;
in vec3 toLight;
out vec4 fragColor;

void main()
{
    vec3 n = normalize(normal - 0.5 + vec3(0.0, 0.0, 0.7));
    n = gl_FrontFacing ? n : -n;
    vec3 base = gl_FrontFacing ? frontColor : backColor;
    float ndotl = max(dot(n, normalize(toLight - 0.5 + vec3(0.0, 0.0, 0.6))), 0.0);
    vec2 s = gl_FragCoord.xy / resolution - 0.5;
    float vignette = 1.0 - dot(s, s);
    fragColor = vec4(base * (0.2 + 0.8 * ndotl) * vignette, 1.0);
}
