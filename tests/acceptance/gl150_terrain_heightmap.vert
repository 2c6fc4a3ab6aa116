// exercises: GLSL 1.50 vertex-stage texture() of a height map (terrain displacement: GLSL reads the base level there, WGSL needs textureSampleLevel), projMatrix/mdlMatrix/camMatrix uniforms, global initialised from a uniform
#version 150
in vec3 inPosition;
in vec2 inTexCoord;
uniform sampler2D heightMap;
uniform mat4 projMatrix;
uniform mat4 camMatrix;
uniform mat4 mdlMatrix;
uniform float heightScale;
out vec2 texCoord;
out float height;
mat4 modelView = camMatrix * mdlMatrix;
void main()
{
    height = texture(heightMap, inTexCoord).r;
    texCoord = inTexCoord;
    vec3 p = inPosition + vec3(0.0, height * heightScale, 0.0);
    gl_Position = projMatrix * modelView * vec4(p, 1.0);
}
