// exercises: GLSL 1.50 gl_PrimitiveID in a fragment shader without a geometry shader (the index of the triangle in the draw), int % and bit ops on it for a per-triangle debug colour
// pending: E0301 validation failed: The type of [3] doesn't match the type stored in [4] (int id = gl_PrimitiveID: the built-in is not typed int)
#version 150

in vec2 uv;
out vec4 fragColor;

void main()
{
    int id = gl_PrimitiveID;
    vec3 c = vec3(float(id % 4), float((id / 4) % 4), float((id >> 4) & 3)) / 3.0;
    fragColor = vec4(c * 0.7 + vec3(uv, 0.5) * 0.3, 1.0);
}
