// exercises: #version 430 core a shader storage block (layout(std430, binding = 0) buffer) with a runtime-sized array of structs read by gl_VertexID, readonly qualifier, .length() on the runtime array
// pending: E0205 storage buffers are not part of classic effects
#version 430 core
struct Particle {
    vec4 position;
    vec4 color;
};

layout(std430, binding = 0) readonly buffer Particles {
    Particle particles[];
};

uniform mat4 viewProjection;
out vec4 vColor;

void main()
{
    int count = particles.length();
    Particle p = particles[gl_VertexID % max(count, 1)];
    vColor = p.color;
    gl_Position = viewProjection * vec4(p.position.xyz, 1.0);
}
