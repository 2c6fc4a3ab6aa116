// exercises: ES 1.00 fragment side of a pair whose vertex stage uses `#pragma STDGL invariant(all)`: the input declared `invariant varying` so its invariance matches (the pragma covers outputs only), texture2D with the transformed uv, scanline tint with smoothstep
#version 100
precision mediump float;

uniform sampler2D u_tex;

invariant varying vec2 v_uv;

void main()
{
    vec3 c = texture2D(u_tex, v_uv).rgb;
    float scan = 0.85 + 0.15 * smoothstep(0.3, 0.7, fract(v_uv.y * 8.0));
    gl_FragColor = vec4(c * scan, 1.0);
}
