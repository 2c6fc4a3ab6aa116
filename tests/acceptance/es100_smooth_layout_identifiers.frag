// exercises: ES 1.00 `smooth`, `layout`, `centroid` and `uint` as identifiers (keywords only from ESSL 3.00), a sprite-atlas lookup with texture2D and a smoothstep edge
#version 100
precision mediump float;

uniform sampler2D u_atlas;
uniform vec4 layout; // sprite rectangle in the atlas

varying vec2 v_uv;

void main()
{
    vec2 centroid = layout.xy + layout.zw * 0.5;
    vec2 uv = layout.xy + fract(v_uv) * layout.zw;
    float uint = length(uv - centroid) / length(layout.zw * 0.5);
    float smooth = 1.0 - smoothstep(0.9, 1.0, uint);
    vec4 c = texture2D(u_atlas, uv);
    gl_FragColor = vec4(c.rgb, c.a * smooth);
}
