// exercises: GLSL 1.20 point sprites: gl_PointSize written from a distance-attenuated size, gl_Point.size and gl_Point.distanceConstantAttenuation state, ftransform
// pending: E0300 gl_Point (point parameters state) is not lowered: Unknown variable: gl_Point; gl_PointSize as well
#version 120

void main()
{
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    float d = length(eye.xyz);
    gl_PointSize = clamp(gl_Point.size * 8.0 / (gl_Point.distanceConstantAttenuation + 0.2 * d), 1.0, 32.0);
    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
