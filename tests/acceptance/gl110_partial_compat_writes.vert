// exercises: GLSL 1.10 compatibility varyings written piecewise: gl_TexCoord[0].st and gl_TexCoord[0].pq in separate statements, gl_FrontColor.rgb then gl_FrontColor.a, gl_TexCoord[1].xy += after a first write, gl_Position written by components
#version 110

void main()
{
    gl_TexCoord[0].st = gl_MultiTexCoord0.st;
    gl_TexCoord[0].pq = vec2(0.5, 1.0);
    gl_TexCoord[1] = vec4(gl_MultiTexCoord0.ts, 0.0, 1.0);
    gl_TexCoord[1].xy += vec2(0.25);
    gl_FrontColor.rgb = gl_Normal * 0.25 + 0.5;
    gl_FrontColor.a = 1.0;
    vec4 p = gl_ModelViewProjectionMatrix * gl_Vertex;
    gl_Position.xy = p.xy;
    gl_Position.zw = p.zw;
}
