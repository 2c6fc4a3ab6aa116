// exercises: globals initialised with non-constant expressions (uniforms, inputs, a function call), which naga's frontend would silently drop: moved to the start of main in declaration order
#version 150
in vec3 inPosition;
in vec3 inNormal;
in vec2 inTexCoord;
uniform mat4 projMatrix;
uniform mat4 camMatrix;
uniform mat4 mdlMatrix;
mat3 normalMatrix = mat3(camMatrix * mdlMatrix);
vec2 uv = inTexCoord;
vec2 uv2 = uv * 2.0, uv3 = uv2 + vec2(1.0);
const float K = 0.5;
float k = K * 2.0;
vec3 n = normalize(normalMatrix * inNormal);
out vec2 texCoord;
out vec3 exNormal;
void main()
{
    texCoord = uv + uv2 * 0.0 + uv3 * 0.0;
    exNormal = n * k;
    gl_Position = projMatrix * camMatrix * mdlMatrix * vec4(inPosition, 1.0);
}
