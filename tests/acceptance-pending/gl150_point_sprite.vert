// exercises: GLSL 1.50 point sprites: gl_PointSize written from a distance attenuation, particle colour passed on
// pending: E0900 internal error: naga could not write WGSL: Unsupported builtin value: PointSize
#version 150

uniform mat4 modelViewProjection;
uniform float pointScale;

in vec3 position;
in vec4 color;

out vec4 particleColor;

void main()
{
    gl_Position = modelViewProjection * vec4(position, 1.0);
    gl_PointSize = pointScale * 16.0 / max(gl_Position.w, 0.1);
    particleColor = color;
}
