// exercises: GLSL 1.10 gl_DepthRange.near, .far and .diff uniform state, gl_FragCoord.z normalised into it for a depth visualisation
// pending: E0300 the gl_DepthRange uniform state is not lowered: Unknown variable: gl_DepthRange
#version 110

varying vec3 color;

void main()
{
    float z = (gl_FragCoord.z - gl_DepthRange.near) / gl_DepthRange.diff;
    float farTerm = gl_DepthRange.far * 0.1;
    gl_FragColor = vec4(color * (0.5 + 0.5 * z) + farTerm, 1.0);
}
