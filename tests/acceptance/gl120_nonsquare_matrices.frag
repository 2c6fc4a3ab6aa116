// exercises: GLSL 1.20 non-square matrices: mat2x3, mat3x2, mat2x4, mat4x2, mat3x4, mat4x3 (and mat2x2/mat3x3/mat4x4 spellings), constructors from scalars, columns and other matrices, products of compatible shapes, transpose, column access
#version 120

uniform float amount;

varying vec3 albedo;
varying vec2 uv;

void main()
{
    // 2 columns of 3: maps a 2D offset into RGB
    mat2x3 uvToColor = mat2x3(vec3(0.6, 0.2, 0.1), vec3(0.1, 0.3, 0.6));
    vec3 fromUv = uvToColor * uv;                          // mat2x3 * vec2 -> vec3

    mat3x2 colorToUv = transpose(uvToColor);               // mat3x2
    vec2 back = colorToUv * albedo;                        // mat3x2 * vec3 -> vec2
    mat2 gram = colorToUv * uvToColor;                     // mat3x2 * mat2x3 -> mat2

    mat4x3 affine = mat4x3(1.0);                           // 4 columns of 3, diagonal 1
    affine[3] = vec3(0.05, 0.1, 0.0);
    vec3 moved = affine * vec4(albedo, 1.0);

    mat3x4 wide = mat3x4(mat4(0.5));                       // from a bigger matrix
    vec4 w = wide * albedo;
    mat2x4 tall = mat2x4(vec4(0.2, 0.1, 0.0, 0.3), vec4(0.0, 0.2, 0.3, 0.1));
    mat4x2 tallT = transpose(tall);
    vec2 rowMix = tallT * vec4(albedo, 1.0);
    mat3x3 square = mat3x3(gram[0].x, 0.0, 0.0, 0.0, gram[1].y, 0.0, 0.0, 0.0, 1.0);
    mat4x4 ident = mat4x4(1.0);

    vec3 color = 0.45 * moved + 0.25 * fromUv + 0.1 * w.xyz;
    color += 0.1 * vec3(back, rowMix.x + rowMix.y) * amount;
    color = (square * color) * 0.8 + 0.2 * (ident * vec4(albedo, 1.0)).rgb;
    gl_FragColor = vec4(clamp(color, 0.0, 1.0), 1.0);
}
