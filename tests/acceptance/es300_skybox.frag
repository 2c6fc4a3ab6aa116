#version 300 es
// exercises: ES 3.00, uniform samplerCube with texture(), normalize of interpolated direction, mediump precision
precision mediump float;

uniform samplerCube skybox;
uniform float exposure;

in vec3 vDirection;

out vec4 fragColor;

void main()
{
    vec3 c = texture(skybox, normalize(vDirection)).rgb * exposure;
    fragColor = vec4(c, 1.0);
}
