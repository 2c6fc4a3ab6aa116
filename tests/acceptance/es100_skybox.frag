// exercises: ES 1.00 uniform samplerCube, textureCube, precision mediump float
#version 100
precision mediump float;

uniform samplerCube u_skybox;

varying vec3 v_dir;

void main()
{
    gl_FragColor = textureCube(u_skybox, v_dir);
}
