// exercises: GLSL 4.20 packing built-ins: packUnorm2x16/unpackUnorm2x16, packSnorm2x16/unpackSnorm2x16, packUnorm4x8/unpackUnorm4x8, packSnorm4x8/unpackSnorm4x8, packHalf2x16/unpackHalf2x16; known bit patterns (packUnorm4x8(vec4(1, 0, 0, 1)) == 0xFF0000FF, first component in the low bits), clamping of out-of-range inputs, quantisation to 8 bits shown as banding
// pending: E0301 validation failed: Shader requires capability Capabilities(SHADER_FLOAT16_IN_FLOAT32) (packHalf2x16/unpackHalf2x16)
#version 420 core

in vec2 uv;
out vec4 fragColor;

void main()
{
    uint pu2 = packUnorm2x16(uv);
    vec2 uu2 = unpackUnorm2x16(pu2);                           // uv to 16 bits
    uint ps2 = packSnorm2x16(uv * 2.0 - 1.0);
    vec2 us2 = unpackSnorm2x16(ps2) * 0.5 + 0.5;
    uint pu4 = packUnorm4x8(vec4(uv, 1.0 - uv.x, 2.0));        // 2.0 clamps to 1
    vec4 uu4 = unpackUnorm4x8(pu4);
    uint ps4 = packSnorm4x8(vec4(uv * 2.0 - 1.0, -3.0, 0.6));  // -3 clamps to -1
    vec4 us4 = unpackSnorm4x8(ps4);
    uint ph = packHalf2x16(vec2(uv.x * 4.0, -uv.y));
    vec2 uh = unpackHalf2x16(ph);
    uint known = packUnorm4x8(vec4(1.0, 0.0, 0.0, 1.0));
    uint lowHalf = packUnorm2x16(vec2(1.0, 0.0));              // 65535 in the low 16 bits
    bool ok = known == 4278190335u && lowHalf == 65535u && uu4.w == 1.0 && us4.z == -1.0;

    vec3 col;
    col.r = uu2.x * 0.4 + us2.y * 0.3 + uu4.z * 0.3;
    col.g = floor(uu4.y * 8.0) / 8.0 * 0.5 + us4.x * 0.25 + 0.25;
    col.b = uh.x * 0.15 - uh.y * 0.4 + float(ps4 >> 24) / 255.0 * 0.2;
    fragColor = vec4(ok ? clamp(col, 0.0, 1.0) : vec3(1.0, 0.0, 1.0), 1.0);
}
