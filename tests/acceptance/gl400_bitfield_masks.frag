// exercises: #version 400 core bitfieldExtract (uint and int), bitfieldInsert, bitfieldReverse, bitCount on an int, findLSB, findMSB on uvec2(gl_FragCoord.xy) pixel coordinates, ^ | & >> on uint, a screen-space bit pattern mixed over a texture
#version 400 core
uniform sampler2D baseMap;

in vec2 vUv;
out vec4 fragColor;

void main()
{
    uvec2 p = uvec2(gl_FragCoord.xy);
    uint cell = bitfieldExtract(p.x, 2, 3) ^ bitfieldExtract(p.y, 2, 3);   // 0 .. 7
    uint merged = bitfieldInsert(p.x, p.y, 4, 3) & 127u;                    // 0 .. 127
    uint reversed = bitfieldReverse(p.x) >> 26;                              // 0 .. 63
    int ones = bitCount(int(p.x ^ p.y));                                         // 0 .. 6
    int low = findLSB(p.x | 64u);                                            // 0 .. 6
    int high = findMSB(p.y + 1u);                                            // 0 .. 5
    int signedField = bitfieldExtract(int(p.x) - 24, 1, 4);                  // -8 .. 7

    vec3 base = texture(baseMap, vUv).rgb;
    vec3 pattern = vec3(float(cell) / 7.0, float(merged) / 127.0, float(reversed) / 63.0);
    float counts = float(ones + low + high) / 17.0 + float(signedField + 8) / 32.0;
    fragColor = vec4(mix(base, pattern, 0.4) * (0.6 + 0.4 * counts), 1.0);
}
