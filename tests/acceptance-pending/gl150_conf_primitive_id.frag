// exercises: GLSL 1.50 fragment input gl_PrimitiveID (without a geometry shader: the index of the triangle in the draw), per-triangle colour from its bits
// pending: E0301 validation failed: The type of [3] doesn't match the type stored in [4] (gl_PrimitiveID is int in GLSL, u32 in WGSL)
#version 150

in vec2 uv;
out vec4 fragColor;

void main()
{
    int id = gl_PrimitiveID;
    vec3 tri = vec3(float(id & 1), float((id >> 1) & 1), float((id >> 2) & 1));
    fragColor = vec4(tri * 0.5 + vec3(uv, 0.2) * 0.5, 1.0);
}
