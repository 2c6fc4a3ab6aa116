// exercises: GLSL 1.20 gl_PointCoord for a round, soft sprite, gl_Color
// pending: E0900 gl_PointCoord: naga could not write WGSL: Unsupported builtin value: PointCoord (WebGPU has no point sprites)
#version 120

void main()
{
    float r = length(gl_PointCoord - vec2(0.5));
    gl_FragColor = vec4(gl_Color.rgb * smoothstep(0.5, 0.3, r), 1.0);
}
