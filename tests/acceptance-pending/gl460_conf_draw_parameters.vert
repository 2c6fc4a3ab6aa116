// exercises: GLSL 4.60 vertex draw parameters gl_BaseVertex, gl_BaseInstance and gl_DrawID (0 for a plain single draw), gl_VertexID and gl_InstanceID next to them, all in arithmetic only
// pending: E0301 validation failed: Argument 4 varying error: Capability Capabilities(DRAW_INDEX) is not supported (gl_DrawID; gl_BaseVertex/gl_BaseInstance)
#version 460 core

layout(location = 0) in vec3 position;
layout(location = 1) in vec2 texcoord;
uniform mat4 modelViewProjection;
layout(location = 0) out vec3 shade;

void main()
{
    float extra = float(gl_BaseVertex + gl_BaseInstance + gl_DrawID + gl_InstanceID);
    shade = vec3(texcoord, 0.5) + vec3(extra * 0.1);
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
