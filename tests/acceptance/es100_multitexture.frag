// exercises: ES 1.00 multitexturing (terrain splat: blend map + 3 detail textures), uniform float tiling
#version 100
precision mediump float;

uniform sampler2D u_blendMap;
uniform sampler2D u_grass;
uniform sampler2D u_dirt;
uniform sampler2D u_rock;
uniform float u_tiling;

varying vec2 v_uv;

void main()
{
    vec3 blend = texture2D(u_blendMap, v_uv).rgb;
    vec2 tiled = v_uv * u_tiling;
    vec3 c = texture2D(u_grass, tiled).rgb * blend.r
           + texture2D(u_dirt, tiled).rgb * blend.g
           + texture2D(u_rock, tiled).rgb * blend.b;
    gl_FragColor = vec4(c, 1.0);
}
