// exercises: #version 330 core instancing with gl_InstanceID indexing a uniform vec2 offsets[9] array, per-instance scale from float(gl_InstanceID), layout(location = 0/1/2) in, a colour attribute passed on
#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aColor;
layout(location = 2) in vec2 aTexCoords;

uniform vec2 offsets[9];
uniform float spread;

out vec3 fColor;
out vec2 fTexCoords;

void main()
{
    vec2 offset = (offsets[gl_InstanceID] - 0.5) * spread * 0.2;
    float scale = 1.0 / (1.0 + 0.1 * float(gl_InstanceID));
    fColor = aColor * scale;
    fTexCoords = aTexCoords + offset;
    gl_Position = vec4(aPos.xy * scale + offset, 0.0, 1.0);
}
