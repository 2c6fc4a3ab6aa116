#version 310 es
// exercises: ESSL 3.10 bit-field built-ins on int, uint, ivec and uvec: bitfieldExtract (signed and unsigned), bitfieldInsert, bitfieldReverse, bitCount (results converted with int()), findLSB, findMSB (including the -1 results for 0 and for negative ints), decoding packed material flags from a cell index
precision highp float;
precision highp int;

uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

void main() {
    uvec2 cell = uvec2(v_uv * 16.0);
    uint word = (cell.x << 4u) | cell.y;                         // 0..255
    uint lowNib = bitfieldExtract(word, 0, 4);
    uint highNib = bitfieldExtract(word, 4, 4);
    int signedField = bitfieldExtract(int(word), 2, 3);          // -4..3
    uint merged = bitfieldInsert(word, 5u, 8, 3);
    uvec2 mergedV = bitfieldInsert(cell, uvec2(3u), 2, 2);
    uint rev = bitfieldReverse(word) >> 24u;
    ivec2 revI = bitfieldReverse(ivec2(cell)) >> 28;
    int ones = int(bitCount(word));
    ivec2 onesV = ivec2(bitCount(cell));
    int lsb = findLSB(word);                                     // -1 for 0
    int msb = findMSB(word);
    ivec2 msbI = findMSB(ivec2(cell) - 8);                       // negative values too
    ivec2 lsbV = findLSB(cell);
    vec3 c = texture(u_tex, v_uv).rgb * 0.4;
    c += 0.3 * vec3(float(lowNib) / 15.0, float(highNib) / 15.0, float(signedField + 4) / 7.0);
    c += 0.1 * vec3(float(merged >> 8u) / 7.0, float(rev) / 255.0, float(ones) / 8.0);
    c += 0.05 * vec3(float(lsb + 1) / 8.0, float(msb + 1) / 8.0, float(onesV.x + onesV.y) / 8.0);
    c += 0.02 * vec3(vec2(msbI + 1), float(lsbV.x + lsbV.y)) + 0.01 * vec3(vec2(mergedV), float(revI.x));
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
