// exercises: GLSL 1.30 interpolation qualifiers on fragment inputs matching the vertex stage: smooth, noperspective, centroid, flat float and flat int, a checker from each interpolated set of coordinates
#version 130

smooth in vec2 perspUV;
noperspective in vec2 screenUV;
centroid in vec3 centroidColor;
flat in float flatShade;
flat in int cornerId;

out vec4 fragColor;

float checker(vec2 p)
{
    vec2 s = sin(p * 25.0);
    return smoothstep(-0.3, 0.3, s.x * s.y);
}

void main()
{
    float a = checker(perspUV);
    float b = checker(screenUV);
    vec3 c = vec3(a, b, 0.5 * (a + b)) * 0.6 + centroidColor * 0.3;
    c *= 0.6 + 0.4 * flatShade;
    c += 0.02 * float(cornerId & 1);
    fragColor = vec4(c, 1.0);
}
