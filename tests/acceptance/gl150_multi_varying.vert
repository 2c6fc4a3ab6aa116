// exercises: #version 150, several loose out varyings (no locations), vertex colour + uv + normal + eye pos
#version 150

uniform mat4 modelView;
uniform mat4 projection;
uniform mat3 normalMatrix;

in vec3 inPosition;
in vec3 inNormal;
in vec4 inColor;
in vec2 inUV0;
in vec2 inUV1;

out vec3 eyePosition;
out vec3 eyeNormal;
out vec4 vertColor;
out vec2 uv0;
out vec2 uv1;

void main()
{
    vec4 p = modelView * vec4(inPosition, 1.0);
    eyePosition = p.xyz;
    eyeNormal = normalMatrix * inNormal;
    vertColor = inColor;
    uv0 = inUV0;
    uv1 = inUV1;
    gl_Position = projection * p;
}
