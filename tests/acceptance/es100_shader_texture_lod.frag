// exercises: ES 1.00 #extension GL_EXT_shader_texture_lod in a fragment shader: texture2DLodEXT, texture2DProjLodEXT (vec3/vec4), texture2DGradEXT, texture2DProjGradEXT, textureCubeLodEXT, textureCubeGradEXT (glossy reflection by roughness level)
#version 100
#extension GL_EXT_shader_texture_lod : require
precision mediump float;

uniform sampler2D u_albedo;
uniform samplerCube u_specEnv;
uniform float u_roughness;

varying vec2 v_uv;
varying vec3 v_normal;
varying vec3 v_view;

void main()
{
    float lod = u_roughness * 5.0;
    vec3 a0 = texture2DLodEXT(u_albedo, v_uv, 0.0).rgb;
    vec3 a1 = texture2DProjLodEXT(u_albedo, vec3(v_uv, 1.0), lod).rgb;
    vec3 a2 = texture2DProjLodEXT(u_albedo, vec4(v_uv * 0.5, 0.0, 0.5), 1.0).rgb;
    vec2 dx = vec2(0.01, 0.0), dy = vec2(0.0, 0.01);
    vec3 g = texture2DGradEXT(u_albedo, v_uv, dx * 4.0, dy * 4.0).rgb;
    vec3 gp = texture2DProjGradEXT(u_albedo, vec3(v_uv, 1.0), dx, dy).rgb;
    vec3 r = reflect(normalize(v_view + vec3(0.0, 0.0, -0.001)), normalize(v_normal + vec3(0.0, 0.0, 0.001)));
    vec3 spec = textureCubeLodEXT(u_specEnv, r, lod).rgb;
    vec3 specG = textureCubeGradEXT(u_specEnv, r, vec3(0.02), vec3(0.02)).rgb;
    vec3 albedo = (a0 + a1 + a2 + g + gp) / 5.0;
    gl_FragColor = vec4(mix(albedo, 0.5 * (spec + specG), 0.35), 1.0);
}
