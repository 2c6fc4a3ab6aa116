// exercises: ES 1.00 #extension GL_OES_texture_3D: sampler3D, texture3D and texture3DProj for a colour-grading lookup table
// pending: E0206 `sampler3D` is not supported: effects sample sampler2D and samplerCube
#version 100
#extension GL_OES_texture_3D : enable
precision mediump float;
precision mediump sampler3D;

uniform sampler2D u_scene;
uniform sampler3D u_lut;
uniform float u_strength;

varying vec2 v_uv;

void main()
{
    vec3 c = texture2D(u_scene, v_uv).rgb;
    vec3 graded = texture3D(u_lut, c * 0.9375 + 0.03125).rgb;
    vec3 graded2 = texture3DProj(u_lut, vec4(c, 1.0)).rgb;
    gl_FragColor = vec4(mix(c, 0.5 * (graded + graded2), u_strength), 1.0);
}
