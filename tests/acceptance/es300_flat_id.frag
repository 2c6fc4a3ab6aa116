#version 300 es
// exercises: ES 3.00 `flat in int`, integer to colour hashing with bit ops, uniform int selected id, highp int precision
precision highp float;
precision highp int;

uniform int selectedId;

flat in int vObjectId;
flat in uint vVertex;

out vec4 fragColor;

vec3 idToColor(int id)
{
    int r = (id * 73) & 255;
    int g = (id * 151) & 255;
    int b = (id * 37 + int(vVertex & 1u) * 16) & 255;
    return vec3(float(r), float(g), float(b)) / 255.0;
}

void main()
{
    vec3 c = idToColor(vObjectId);
    if (vObjectId == selectedId)
        c = vec3(1.0, 0.5, 0.0);
    fragColor = vec4(c, 1.0);
}
