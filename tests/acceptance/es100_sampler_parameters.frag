// exercises: ES 1.00 samplers as function parameters (sampler2D and samplerCube passed to helpers, called with different uniforms), a helper returning a lookup, texture2D/textureCube inside the helpers in uniform control flow
#version 100
precision mediump float;

uniform sampler2D u_base;
uniform sampler2D u_detail;
uniform samplerCube u_env;

varying vec2 v_uv;
varying vec3 v_normal;

vec3 tiled(sampler2D tex, vec2 uv, float tiles)
{
    return texture2D(tex, uv * tiles).rgb;
}

vec3 envTint(samplerCube cube, vec3 dir, vec3 base)
{
    return mix(base, textureCube(cube, dir).rgb, 0.3);
}

void main()
{
    vec3 base = tiled(u_base, v_uv, 1.0);
    vec3 detail = tiled(u_detail, v_uv, 4.0);
    vec3 c = base * (0.6 + 0.8 * detail);
    c = envTint(u_env, v_normal + vec3(v_uv - 0.5, 0.0), c);
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
