// cube_envmap.hlsl -- cube-map mirror reflection, reflection vector computed per VERTEX in world
// space, the HLSL version of ../cube_envmap.vert and ../cube_envmap.frag (read those for the
// math: R = reflect(I, N), why world space, the camera recovered from worldToView), compiled to
// SPIR-V by glslang and used by cube_envmap.ron in this folder.
//
// Compile (build.sh in this folder does it for every *.hlsl):
//   glslangValidator -D -V -S vert -e vsMain --shift-sampler-binding 4 cube_envmap.hlsl -o cube_envmap.vert.spv
//   glslangValidator -D -V -S frag -e psMain --shift-sampler-binding 4 cube_envmap.hlsl -o cube_envmap.frag.spv
//
// effectc binds `environment_texture` and `environment_sampler` to the effect's cube texture
// `environment` and the members of the cbuffer to the effect's uniforms by name; the register
// numbers are moved to its binding model (the sampler shift only keeps t0 and s0 apart inside one
// module).
//
// Matrices: `column_major` (HLSL's default) stores each column of the HLSL matrix contiguously,
// which is how the runtime uploads the GL matrices, so the HLSL matrix is the GL matrix and
// mul(M, v) is GLSL's M * v.  HLSL indexes m[row][column] where GLSL indexes m[column][row]:
// GLSL's worldToView[3].xyz (the translation column) is the elements [0][3], [1][3], [2][3]
// here.  (Not the matrix swizzle worldToView._m03_m13_m23: glslang 12 prints "Missing
// functionality: matrix swizzle", exits 0 and writes invalid SPIR-V.)
// Do not compile with --iy/--invert-y: the runtime's projection is already WebGPU's (y up,
// depth 0..1).

cbuffer Uniforms : register(b0) {
    column_major float4x4 modelToWorld;
    column_major float4x4 worldToView;
    column_major float4x4 viewToClip;
};

TextureCube  environment_texture : register(t0);
SamplerState environment_sampler : register(s0);

struct VSInput {
    float3 position : POSITION;          // location 0
    float3 normal   : NORMAL;            // location 1
};

struct VSOutput {
    float4 clip       : SV_Position;
    float3 reflection : TEXCOORD0;       // location 0: world-space reflection vector
};

// HLSL has no inverse(): the cofactor inverse of a 3x3 matrix, adjugate / determinant.  The same
// arithmetic as the helper naga writes for the GLSL's inverse(mat3(...)), with every index pair
// swapped (m[r][c] here is m[c][r] there).
float3x3 inverse3x3(float3x3 m) {
    float3x3 adj;
    adj[0][0] =  (m[1][1] * m[2][2] - m[1][2] * m[2][1]);
    adj[0][1] = -(m[0][1] * m[2][2] - m[0][2] * m[2][1]);
    adj[0][2] =  (m[0][1] * m[1][2] - m[0][2] * m[1][1]);
    adj[1][0] = -(m[1][0] * m[2][2] - m[1][2] * m[2][0]);
    adj[1][1] =  (m[0][0] * m[2][2] - m[0][2] * m[2][0]);
    adj[1][2] = -(m[0][0] * m[1][2] - m[0][2] * m[1][0]);
    adj[2][0] =  (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    adj[2][1] = -(m[0][0] * m[2][1] - m[0][1] * m[2][0]);
    adj[2][2] =  (m[0][0] * m[1][1] - m[0][1] * m[1][0]);

    float det = m[0][0] * (m[1][1] * m[2][2] - m[2][1] * m[1][2])
              - m[1][0] * (m[0][1] * m[2][2] - m[2][1] * m[0][2])
              + m[2][0] * (m[0][1] * m[1][2] - m[1][1] * m[0][2]);

    return adj * (1.0 / det);
}

VSOutput vsMain(VSInput i) {
    VSOutput o;
    float4 worldPosition = mul(modelToWorld, float4(i.position, 1.0));

    // view -> world for directions, and the camera position in world space (no cameraPosition
    // uniform: the camera is the point worldToView maps to the origin).  (float3x3)M is GLSL's
    // mat3(M), the upper-left 3x3 part.
    float3x3 viewToWorldDir = inverse3x3((float3x3)worldToView);
    float3 translation = float3(worldToView[0][3], worldToView[1][3], worldToView[2][3]);
    float3 cameraWorld = -mul(viewToWorldDir, translation);

    float3x3 normalMatrix = transpose(inverse3x3((float3x3)modelToWorld));
    float3 N = normalize(mul(normalMatrix, i.normal));
    float3 I = normalize(worldPosition.xyz - cameraWorld);   // eye -> surface

    o.reflection = reflect(I, N);

    // viewToClip * worldToView * worldPosition, grouped as GLSL does: matrix product first.
    o.clip = mul(mul(viewToClip, worldToView), worldPosition);
    return o;
}

// The cube lookup uses only the direction, so the interpolated vector needs no normalize().
float4 psMain(VSOutput i) : SV_Target0 {
    return float4(environment_texture.Sample(environment_sampler, i.reflection).rgb, 1.0);
}
