// exercises: GLSL 1.30 textureProj(sampler2D, vec4) divides only s and t by q (the third component is ignored, as a projector's depth is), textureProj(sampler2D, vec3) with the divisor in z, textureProjLod(sampler2D, vec4)
#version 130

uniform sampler2D slide;

in vec4 projCoord;
out vec4 fragColor;

void main()
{
    float q = 0.7 + 0.6 * projCoord.w;
    vec4 p = vec4(projCoord.xy * q, 5.0 * projCoord.z - 2.0, q);   // z must not matter
    vec4 a = textureProj(slide, p);
    vec4 b = textureProj(slide, vec3(projCoord.yx * q, q));
    vec4 c = textureProjLod(slide, vec4(p.xy, -3.0, p.w), 0.0);
    fragColor = vec4(a.rgb * 0.5 + b.rgb * 0.25 + c.rgb * 0.25, 1.0);
}
