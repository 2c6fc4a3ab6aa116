// exercises: GLSL 1.20 the built-in uniform gl_DepthRange (near, far and diff = far - near, 0, 1 and 1 by default) read in a fragment shader, gl_FragCoord.z mapped through it
// pending: E0300 GLSL error: Unknown variable: gl_DepthRange
#version 120

varying vec2 uv;

void main()
{
    float near = gl_DepthRange.near;
    float far = gl_DepthRange.far;
    float diff = gl_DepthRange.diff;
    float z = (gl_FragCoord.z - near) / diff;
    vec3 col = vec3(uv, 0.2) * 0.6 + vec3(z * 0.3, far * 0.2, (diff - (far - near)) + 0.1);
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
