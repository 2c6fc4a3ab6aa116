// exercises: GLSL 1.40 samplerBuffer (core in 1.40) read with texelFetch at an integer index, textureSize of a buffer texture
// pending: E0206 `samplerBuffer` is not supported: effects sample sampler2D and samplerCube
#version 140

uniform samplerBuffer palette;
in vec2 uv;
out vec4 fragColor;

void main()
{
    int n = textureSize(palette);
    int i = int(uv.x * float(n));
    vec4 c = texelFetch(palette, i);
    fragColor = vec4(c.rgb * 0.8 + vec3(uv.y * 0.2), 1.0);
}
