// exercises: ES 1.00 #extension GL_EXT_frag_depth: gl_FragDepthEXT written from a sphere impostor depth, gl_FragColor
// pending: E0300 GLSL error: Unknown variable: gl_FragDepthEXT
#version 100
#extension GL_EXT_frag_depth : enable
precision highp float;

uniform vec3 u_color;

varying vec2 v_uv;

void main()
{
    vec2 p = v_uv * 2.0 - 1.0;
    float r2 = dot(p, p);
    float z = sqrt(max(1.0 - r2, 0.0));
    gl_FragDepthEXT = 0.5 - 0.25 * z;
    float shade = 0.3 + 0.7 * z;
    gl_FragColor = vec4(u_color * shade, 1.0);
}
