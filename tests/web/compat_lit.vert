#version 120
// Every view-dependent matrix a classic shader can read, each position and normal computed two
// ways and averaged, so a page that fills either wrongly draws a different frame.
uniform mat4 modelToWorld;
uniform mat4 worldToClip;
uniform mat4 modelToView;
uniform mat3 viewNormal;
varying vec3 normal;
varying vec3 eyePosition;
varying vec3 halfVector;
varying vec2 uv;

void main()
{
    vec4 world = modelToWorld * gl_Vertex;
    gl_Position = 0.5 * (gl_ModelViewProjectionMatrix * gl_Vertex) + 0.5 * (worldToClip * world);
    eyePosition = 0.5 * (gl_ModelViewMatrix * gl_Vertex).xyz + 0.5 * (modelToView * gl_Vertex).xyz;
    normal = gl_NormalMatrix * gl_Normal + viewNormal * gl_Normal;
    halfVector = gl_LightSource[0].halfVector.xyz;
    uv = gl_MultiTexCoord0.xy;
}
