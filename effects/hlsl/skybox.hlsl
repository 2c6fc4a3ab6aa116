// skybox.hlsl -- cube-map sky at the far plane with a rotation-only view, the HLSL version of
// ../skybox.vert and ../skybox.frag (read those for the two tricks: `view: RotationOnly` and
// p.xyww), compiled to SPIR-V by glslang and used by skybox.ron in this folder.
//
// Compile (build.sh in this folder does it for every *.hlsl):
//   glslangValidator -D -V -S vert -e vsMain --shift-sampler-binding 4 skybox.hlsl -o skybox.vert.spv
//   glslangValidator -D -V -S frag -e psMain --shift-sampler-binding 4 skybox.hlsl -o skybox.frag.spv
//
// effectc binds `skybox_texture` and `skybox_sampler` to the effect's cube texture `skybox` and
// the members of the cbuffer to the effect's uniforms by name; the register numbers are moved to
// its binding model (the sampler shift only keeps t0 and s0 apart inside one module).
//
// Matrices: `column_major` (HLSL's default) stores each column of the HLSL matrix contiguously,
// which is how the runtime uploads the GL matrices, so the HLSL matrix is the GL matrix and
// mul(M, v) is GLSL's M * v.  Do not compile with --iy/--invert-y: the runtime's projection is
// already WebGPU's (y up, depth 0..1).

cbuffer Uniforms : register(b0) {
    column_major float4x4 worldToView;   // rotation only (view: RotationOnly)
    column_major float4x4 viewToClip;
};

TextureCube  skybox_texture : register(t0);
SamplerState skybox_sampler : register(s0);

struct VSInput {
    float3 position : POSITION;          // location 0
};

struct VSOutput {
    float4 clip      : SV_Position;
    float3 direction : TEXCOORD0;        // location 0: cube-map lookup direction
};

VSOutput vsMain(VSInput i) {
    VSOutput o;
    o.direction = i.position;
    // viewToClip * worldToView * vec4(position, 1.0), grouped as GLSL does: matrix product first.
    float4 p = mul(mul(viewToClip, worldToView), float4(i.position, 1.0));
    // z = w -> depth 1.0 after the divide, in WebGPU's clip space (0 <= z <= w) as in GL's.
    o.clip = p.xyww;
    return o;
}

// No normalisation: a cube-map lookup only uses the direction.
float4 psMain(VSOutput i) : SV_Target0 {
    return float4(skybox_texture.Sample(skybox_sampler, i.direction).rgb, 1.0);
}
