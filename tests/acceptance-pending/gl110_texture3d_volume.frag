// exercises: GLSL 1.10 sampler3D with texture3D for a solid (volume) texture indexed by object position, and texture3DProj
// pending: E0206 `sampler3D` is not supported: effects sample sampler2D and samplerCube
#version 110

uniform sampler3D volume;

varying vec3 objectPos;

void main()
{
    vec3 c = texture3D(volume, objectPos).rgb;
    vec3 p = texture3DProj(volume, vec4(objectPos, 1.5)).rgb;
    gl_FragColor = vec4(mix(c, p, 0.3), 1.0);
}
