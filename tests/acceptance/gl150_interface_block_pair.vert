// exercises: GLSL 1.50 output interface block with an instance name holding smooth, flat and noperspective members and an array member (`out Vertex {...} vout;`), with a fixed perspective projection built in the shader (the plane tilted away, clip w from 1.4 to 2.6) so the noperspective member differs from the smooth ones
#version 150

uniform mat4 modelViewProjection;
uniform mat4 model;

in vec3 position;
in vec3 normal;
in vec2 texcoord;

out Vertex {
    vec3 worldPos;
    vec3 normal;
    vec2 uv[2];
    flat float shade;
    noperspective vec2 screen;
} vout;

void main()
{
    vec4 world = model * vec4(position, 1.0);
    vout.worldPos = world.xyz;
    vout.normal = mat3(model) * normal;
    vout.uv[0] = texcoord;
    vout.uv[1] = texcoord * 2.0 + 0.25;
    vout.shade = 0.75;
    vec4 p = modelViewProjection * vec4(position, 1.0);
    const mat4 perspective = mat4(1.5, 0.0, 0.0, 0.0,
                                  0.0, 1.5, 0.0, 0.0,
                                  0.0, 0.0, -1.2, -1.0,
                                  0.0, 0.0, -2.2, 0.0);
    gl_Position = perspective * vec4(p.x, 0.6 * p.y, -2.0 - 0.75 * p.y, 1.0);
    vout.screen = gl_Position.xy / gl_Position.w * 0.5 + 0.5;
}
