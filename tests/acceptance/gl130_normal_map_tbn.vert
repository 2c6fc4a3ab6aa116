// exercises: GLSL 1.30 tangent-space normal mapping, vertex stage: TBN from normal and tangent attributes (tangent.w handedness), cross(), light and view vectors moved into tangent space with a transposed mat3 built by hand
#version 130

uniform mat4 modelViewProjection;
uniform vec3 lightPos;
uniform vec3 eyePos;

in vec3 position;
in vec3 normal;
in vec4 tangent;
in vec2 texcoord;

out vec3 tsLight;
out vec3 tsView;
out vec2 uv;

void main()
{
    vec3 n = normalize(normal);
    vec3 t = normalize(tangent.xyz);
    vec3 b = cross(n, t) * (tangent.w < 0.0 ? -1.0 : 1.0);
    mat3 toTangent = mat3(t.x, b.x, n.x,
                          t.y, b.y, n.y,
                          t.z, b.z, n.z);
    tsLight = toTangent * (lightPos - position);
    tsView = toTangent * (eyePos - position);
    uv = texcoord;
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
