// exercises: ES 1.00 texture2DProj with vec4 and vec3 coordinates (projected decal / spotlight cookie)
#version 100
precision mediump float;

uniform sampler2D u_base;
uniform sampler2D u_cookie;
uniform sampler2D u_decal;

varying vec2 v_uv;
varying vec4 v_projCoord;
varying vec3 v_decalCoord;

void main()
{
    vec3 base = texture2D(u_base, v_uv).rgb;
    vec3 cookie = v_projCoord.w > 0.0 ? texture2DProj(u_cookie, v_projCoord).rgb : vec3(0.0);
    vec4 decal = texture2DProj(u_decal, v_decalCoord);
    vec3 c = base * (0.2 + cookie);
    gl_FragColor = vec4(mix(c, decal.rgb, decal.a), 1.0);
}
