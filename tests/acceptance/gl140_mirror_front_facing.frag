// exercises: GLSL 1.40 gl_FrontFacing after a mirrored draw: front and back faces coloured and lit differently (the normal flipped for back faces), texture() modulating both
#version 140

uniform sampler2D tex;

in vec2 uv;
in vec3 n;
out vec4 fragColor;

void main()
{
    vec3 nn = normalize(gl_FrontFacing ? n : -n);
    vec3 tint = gl_FrontFacing ? vec3(0.3, 0.9, 0.4) : vec3(0.9, 0.3, 0.6);
    float d = 0.5 + 0.5 * nn.z;
    fragColor = vec4(texture(tex, uv).rgb * tint * (0.4 + 0.6 * d), 1.0);
}
