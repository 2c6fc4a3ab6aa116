// exercises: GLSL 1.30 interpolation qualifiers on vertex outputs: smooth, noperspective, centroid and flat (a float one, and a flat int that is the same on every vertex), with the plane tilted away and a fixed perspective projection built in the shader (clip w from 1.4 to 2.6, NDC z on both sides of 0) so perspective-correct and screen-linear interpolation differ
#version 130

uniform mat4 modelViewProjection;

in vec3 position;
in vec2 texcoord;

smooth out vec2 perspUV;
noperspective out vec2 screenUV;
centroid out vec3 centroidColor;
flat out float flatShade;
flat out int cornerId;

void main()
{
    perspUV = texcoord;
    screenUV = texcoord;
    centroidColor = vec3(texcoord, 1.0 - texcoord.x);
    flatShade = 0.5;
    cornerId = int(flatShade * 4.0);            // the same on every vertex: no provoking-vertex dependence
    vec4 p = modelViewProjection * vec4(position, 1.0);
    // tilt the plane away from the viewer, then a fixed perspective projection
    const mat4 perspective = mat4(1.5, 0.0, 0.0, 0.0,
                                  0.0, 1.5, 0.0, 0.0,
                                  0.0, 0.0, -1.2, -1.0,
                                  0.0, 0.0, -2.2, 0.0);
    float eyeZ = -2.0 - 0.75 * p.y;
    gl_Position = perspective * vec4(p.x, 0.6 * p.y, eyeZ, 1.0);
}
