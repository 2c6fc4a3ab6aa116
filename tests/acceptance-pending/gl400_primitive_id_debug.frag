// exercises: #version 400 core gl_PrimitiveID in a fragment shader without a geometry stage (a wireframe-debug false colour per triangle)
// pending: E0301 gl_PrimitiveID in a fragment shader: "The type of [5] doesn't match the type stored in [6]" at `int id = gl_PrimitiveID;` (the built-in is not typed int)
#version 400 core
uniform sampler2D baseMap;
in vec2 vUv;
out vec4 FragColor;

void main()
{
    int id = gl_PrimitiveID;
    vec3 debug = vec3(float(id % 3) / 2.0, float(id % 5) / 4.0, float(id % 7) / 6.0);
    FragColor = vec4(mix(texture(baseMap, vUv).rgb, debug, 0.3), 1.0);
}
