// exercises: GLSL 1.10 constructors and conversions: vec from one scalar, from scalars, from shorter vectors combined, from a longer vector (truncation), ivec and bvec from floats (int truncates toward zero, bool is x != 0), float(bool), float(int), int(bool), vec4(bvec4), mat2 from two vec2 columns
#version 110

uniform float bias;

varying vec3 normal;
varying vec2 uv;

void main()
{
    vec4 a = vec4(0.5);                          // every component
    vec4 b = vec4(uv, 0.25, 1.0);                // vec2 + scalars
    vec4 c = vec4(normal.xy, uv);                // vec2 + vec2
    vec3 d = vec3(c);                            // drop w
    vec2 e = vec2(b);                            // drop z, w

    ivec3 cells = ivec3(normal * 2.5);           // truncation toward zero
    ivec2 signedCells = ivec2(vec2(-1.5, 1.5) * uv.x); // -1.5 * x truncates toward zero too
    bvec2 nonZero = bvec2(cells.xy);             // int -> bool
    bvec3 positive = bvec3(normal - 0.5);        // float -> bool: x != 0.0
    float fromBool = float(nonZero.x);
    int fromBoolInt = int(positive.y);
    vec4 fromBvec = vec4(bvec4(true, false, nonZero));

    mat2 m = mat2(vec2(0.9, 0.1), vec2(0.1, 0.8)); // two columns
    vec2 mixed = m * e;

    vec3 color = 0.3 * d + 0.2 * a.rgb * vec3(mixed, 0.5) + 0.1 * vec3(cells) / 2.0;
    color += 0.05 * vec3(fromBool, float(fromBoolInt), float(signedCells.x + signedCells.y + 1));
    color += 0.1 * fromBvec.xyz + vec3(bias * 0.1);
    gl_FragColor = vec4(clamp(color, 0.0, 1.0), 1.0);
}
