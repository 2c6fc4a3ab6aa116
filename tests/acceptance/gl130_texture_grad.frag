// exercises: GLSL 1.30 textureGrad and textureGradOffset with explicit gradients computed from uniforms (anisotropic footprint, no derivatives), textureGrad on samplerCube with vec3 gradients
#version 130

uniform sampler2D detailMap;
uniform samplerCube envMap;
uniform float footprint;

in vec2 uv;
in vec3 dir;
out vec4 fragColor;

void main()
{
    vec2 dx = vec2(footprint * 0.06, 0.0);
    vec2 dy = vec2(0.0, footprint * 0.01);
    vec4 aniso = textureGrad(detailMap, uv, dx, dy);
    vec4 shifted = textureGradOffset(detailMap, uv, dy, dx, ivec2(-2, 1));
    vec3 d = dir * 2.0 - 1.0 + vec3(0.0, 0.0, 1.5);
    vec4 env = textureGrad(envMap, d, vec3(0.02, 0.0, 0.0), vec3(0.0, 0.02, 0.0));
    fragColor = vec4(mix(aniso.rgb, shifted.rgb, 0.3) * 0.7 + env.rgb * 0.3, 1.0);
}
