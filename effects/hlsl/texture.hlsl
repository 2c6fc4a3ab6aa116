// texture.hlsl -- plain texture mapping with trilinear filtering, the HLSL version of
// ../texture.vert and ../texture.frag (read those for the transform chain and the filtering),
// compiled to SPIR-V by glslang and used by texture.ron in this folder.
//
// Compile (build.sh in this folder does it for every *.hlsl):
//   glslangValidator -D -V -S vert -e vsMain --shift-sampler-binding 4 texture.hlsl -o texture.vert.spv
//   glslangValidator -D -V -S frag -e psMain --shift-sampler-binding 4 texture.hlsl -o texture.frag.spv
//
// effectc binds `diffuseMap_texture` and `diffuseMap_sampler` to the effect's texture
// `diffuseMap` and the members of the cbuffer to the effect's uniforms by name; the register
// numbers are moved to its binding model (the sampler shift only keeps t0 and s0 apart inside one
// module).
//
// Matrices: `column_major` (HLSL's default) stores each column of the HLSL matrix contiguously,
// which is how the runtime uploads the GL matrices, so the HLSL matrix is the GL matrix and
// mul(M, v) is GLSL's M * v.  Do not compile with --iy/--invert-y: the runtime's projection is
// already WebGPU's (y up, depth 0..1).

cbuffer Uniforms : register(b0) {
    column_major float4x4 modelToWorld;
    column_major float4x4 worldToView;
    column_major float4x4 viewToClip;
};

Texture2D    diffuseMap_texture : register(t0);
SamplerState diffuseMap_sampler : register(s0);

struct VSInput {
    float3 position : POSITION;          // location 0
    float2 texcoord : TEXCOORD0;         // location 1
};

struct VSOutput {
    float4 clip : SV_Position;
    float2 uv   : TEXCOORD0;             // location 0
};

VSOutput vsMain(VSInput i) {
    VSOutput o;
    o.uv = i.texcoord;
    // viewToClip * worldToView * modelToWorld * vec4(position, 1.0), grouped as GLSL does:
    // the matrix products first, left to right.
    o.clip = mul(mul(mul(viewToClip, worldToView), modelToWorld), float4(i.position, 1.0));
    return o;
}

// Trilinear filtering comes from the sampler state in texture.ron (min: LinearMipmapLinear).
float4 psMain(VSOutput i) : SV_Target0 {
    return diffuseMap_texture.Sample(diffuseMap_sampler, i.uv);
}
