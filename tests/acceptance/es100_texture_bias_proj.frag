// exercises: ES 1.00 fragment texture lookups: texture2D with and without bias, texture2DProj with vec3 and vec4 coordinates (and bias), textureCube with and without bias; a projected slide-projector decal over a base texture
#version 100
precision mediump float;

uniform sampler2D u_base;
uniform sampler2D u_slide;
uniform samplerCube u_env;
uniform float u_bias;

varying vec2 v_uv;
varying vec4 v_projCoord;
varying vec3 v_normal;

void main()
{
    vec4 base = texture2D(u_base, v_uv);
    vec4 blurry = texture2D(u_base, v_uv, 1.0 + u_bias);
    vec3 pc3 = vec3(v_uv * 2.0, 2.0);
    vec4 p3 = texture2DProj(u_slide, pc3);
    vec4 p4 = texture2DProj(u_slide, v_projCoord);
    vec4 p4b = texture2DProj(u_slide, v_projCoord, 0.5);
    vec3 n = v_normal + vec3(v_uv - 0.5, 0.0);
    vec4 env = textureCube(u_env, n);
    vec4 envBlur = textureCube(u_env, n, 2.0);
    vec3 c = mix(base.rgb, blurry.rgb, 0.5);
    c = mix(c, (p3.rgb + p4.rgb + p4b.rgb) / 3.0, 0.4);
    c = mix(c, 0.5 * (env.rgb + envBlur.rgb), 0.3);
    gl_FragColor = vec4(c, 1.0);
}
