// exercises: ES 1.00 multitexturing: base map * lightmap (second uv set derived in the shader), detail texture at 8x tiling modulated 2x, overlay of a decal with its alpha, four sampler2D units
#version 100
precision mediump float;

uniform sampler2D u_base;
uniform sampler2D u_lightmap;
uniform sampler2D u_detail;
uniform sampler2D u_decal;
uniform float u_lightmapScale;

varying vec2 v_uv;
varying vec2 v_uv2;

void main()
{
    vec4 base = texture2D(u_base, v_uv);
    vec3 light = texture2D(u_lightmap, v_uv2 * 0.5 + 0.25).rgb * (1.0 + u_lightmapScale);
    vec3 detail = texture2D(u_detail, v_uv * 8.0).rgb * 2.0;
    vec4 decal = texture2D(u_decal, (v_uv - 0.25) * 2.0);
    vec3 c = base.rgb * light * mix(vec3(1.0), detail, 0.5);
    c = mix(c, decal.rgb, decal.a * 0.5);
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), base.a);
}
