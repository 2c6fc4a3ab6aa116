// exercises: GLSL 1.30 `flat in vec3` and `flat in int` fragment inputs (per-face constant colour as low-poly art does it), int to float
#version 130

flat in vec3 faceColor;
flat in int vertexParity;

out vec4 fragColor;

void main()
{
    fragColor = vec4(faceColor * (0.85 + 0.15 * float(vertexParity)), 1.0);
}
