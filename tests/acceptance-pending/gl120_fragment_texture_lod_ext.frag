// exercises: GLSL 1.20 GL_ARB_shader_texture_lod in a fragment shader: texture2DLod and textureCubeLod with explicit levels (safe inside a branch on a varying), texture2DGradARB with explicit gradients
// pending: E0300 GL_ARB_shader_texture_lod's gradient functions are not translated: Unknown function 'texture2DGradARB' (texture2DLod and textureCubeLod in the fragment stage pass)
#version 120
#extension GL_ARB_shader_texture_lod : require

uniform sampler2D tex;
uniform samplerCube env;
uniform float roughness;

varying vec2 uv;
varying vec3 dir;

void main()
{
    vec3 c;
    if (uv.x > 0.5)                                        // divergent, but no implicit LOD
        c = texture2DLod(tex, uv, roughness * 2.0).rgb;
    else
        c = textureCubeLod(env, dir * 2.0 - 1.0 + vec3(0.0, 0.0, 0.5), roughness * 2.0).rgb;
    vec3 g = texture2DGradARB(tex, uv * 2.0, vec2(0.02, 0.0), vec2(0.0, 0.02)).rgb;
    gl_FragColor = vec4(mix(c, g, 0.3), 1.0);
}
