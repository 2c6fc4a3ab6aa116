#version 310 es
// exercises: ESSL 3.10 atomic counters: layout(binding = 0, offset = 0) uniform atomic_uint, atomicCounterIncrement, overdraw visualisation
// pending: E0010 GLSL syntax error: unexpected identifier `u_fragCount`, expected a `{` (atomic_uint)
precision mediump float;

layout(binding = 0, offset = 0) uniform atomic_uint u_fragCount;

out vec4 o_color;

void main() {
    uint n = atomicCounterIncrement(u_fragCount);
    o_color = vec4(vec3(float(n & 255u) / 255.0), 1.0);
}
