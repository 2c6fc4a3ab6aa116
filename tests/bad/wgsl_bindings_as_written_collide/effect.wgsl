// texture.wgsl -- plain texture mapping, the WGSL twin of texture.vert/texture.frag.
//
// The same effect in WebGPU's own language: one module with both entry points. effectc binds
// `diffuseMap_texture` and `diffuseMap_sampler` to the effect texture `diffuseMap` (unit 0) by
// their names, and the members of the uniform struct to the effect's uniforms by theirs; the
// @group/@binding numbers written here are moved to the effect's binding model.

struct Transforms {
    modelToWorld: mat4x4<f32>,
    worldToView: mat4x4<f32>,
    viewToClip: mat4x4<f32>,
}

@group(0) @binding(1) var<uniform> transforms: Transforms;
@group(0) @binding(1) var diffuseMap_texture: texture_2d<f32>;
@group(0) @binding(2) var diffuseMap_sampler: sampler;

struct VertexOutput {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@vertex
fn vs_main(@location(0) position: vec3<f32>, @location(1) texcoord: vec2<f32>) -> VertexOutput {
    // The products in the GLSL's order, so both round alike.
    let clip = transforms.viewToClip * transforms.worldToView * transforms.modelToWorld * vec4(position, 1.0);
    return VertexOutput(clip, texcoord);
}

// Trilinear filtering comes from the sampler state in texture.ron (LinearMipmapLinear): the
// hardware picks the mip level from the screen-space derivatives of uv.
@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    return textureSample(diffuseMap_texture, diffuseMap_sampler, in.uv);
}
