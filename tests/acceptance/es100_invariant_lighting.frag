// exercises: ES 1.00 fragment side of the invariant Gouraud pair: `invariant varying vec4` input matching the vertex stage's invariance (required in ES 1.00), depth-based tint from a second varying, lowp output colour
#version 100
precision mediump float;

invariant varying vec4 v_color;
varying vec2 v_depth;

void main()
{
    float fade = clamp(0.5 + 0.2 * v_depth.x / max(abs(v_depth.y), 1e-3), 0.0, 1.0);
    lowp vec4 c = vec4(v_color.rgb * (0.75 + 0.25 * fade), v_color.a);
    gl_FragColor = clamp(c, 0.0, 1.0);
}
