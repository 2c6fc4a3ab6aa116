// exercises: `flat in int` varying, integer comparisons and switch, uniform vec3 palette array, uniform int
#version 130

uniform vec3 palette[4];
uniform vec3 lightDir;
uniform int highlightId;

flat in int matId;
flat in vec3 faceNormal;

out vec4 color;

void main()
{
    vec3 base;
    switch (matId) {
    case 0:  base = palette[0]; break;
    case 1:  base = palette[1]; break;
    case 2:  base = palette[2]; break;
    default: base = palette[3]; break;
    }
    float ndotl = max(dot(normalize(faceNormal), normalize(lightDir)), 0.0);
    vec3 c = base * (0.25 + 0.75 * ndotl);
    if (matId == highlightId)
        c = mix(c, vec3(1.0, 1.0, 0.0), 0.5);
    color = vec4(c, 1.0);
}
