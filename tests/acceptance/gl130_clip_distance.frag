// exercises: GLSL 1.30 fragment stage of a user-clip-plane pass (water reflection): texture() with a tint, fragments below the plane removed by gl_ClipDistance in the vertex stage
#version 130

uniform sampler2D reflection;
uniform vec3 waterTint;

in vec2 uv;
out vec4 fragColor;

void main()
{
    fragColor = vec4(texture(reflection, uv).rgb * mix(vec3(1.0), waterTint, 0.4), 1.0);
}
