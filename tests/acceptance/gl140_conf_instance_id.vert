// exercises: GLSL 1.40 gl_InstanceID (new in 1.40; 0 for a single-instance draw) used in arithmetic, in/out vertex stage, int-to-float conversion, a per-instance offset that is zero here
#version 140

uniform mat4 modelViewProjection;
in vec3 position;
in vec3 normal;
in vec2 texcoord;
out vec3 shade;
out vec2 uv;

void main()
{
    float inst = float(gl_InstanceID);
    shade = normal * 0.5 + 0.5 + vec3(inst * 0.1);
    uv = texcoord * (1.0 + inst);
    gl_Position = modelViewProjection * vec4(position + vec3(inst * 2.0, 0.0, 0.0), 1.0);
}
