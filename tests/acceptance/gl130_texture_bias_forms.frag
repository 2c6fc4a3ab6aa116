// exercises: GLSL 1.30 lookups with the optional bias argument: texture(samplerCube, P, bias), textureOffset(sampler2D, P, offset, bias), textureProj(sampler2D, vec3, bias), textureProjOffset(..., bias); textureSize on samplerCube, sampler2DShadow, samplerCubeShadow and sampler2DArrayShadow
#version 130

uniform sampler2D image;
uniform samplerCube env;
uniform sampler2DShadow shadow;
uniform samplerCubeShadow cubeShadow;
uniform sampler2DArrayShadow arrayShadow;
uniform float bias;

in vec2 uv;
in vec3 dir;
out vec4 fragColor;

void main()
{
    vec3 d = dir * 2.0 - 1.0 + vec3(0.0, 0.0, 1.4);
    vec4 e = texture(env, d, bias);
    vec4 a = textureOffset(image, uv, ivec2(2, 1), bias * 2.0);
    vec4 p = textureProj(image, vec3(uv * 0.8, 0.8), 0.5);
    vec4 po = textureProjOffset(image, vec3(uv, 1.0), ivec2(-1, 2), 1.0);
    ivec2 cs = textureSize(env, 0);
    ivec2 ss = textureSize(shadow, 0);
    ivec2 css = textureSize(cubeShadow, 0);
    ivec3 as = textureSize(arrayShadow, 0);
    float sizes = float(cs.x + ss.y + css.x + as.z) / float(cs.x + ss.y + css.x + 2);
    vec3 c = (e.rgb * 0.3 + a.rgb * 0.3 + p.rgb * 0.2 + po.rgb * 0.2) * sizes;
    fragColor = vec4(c, 1.0);
}
