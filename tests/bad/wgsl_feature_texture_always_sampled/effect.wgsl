struct Transforms {
    modelToWorld: mat4x4<f32>,
    worldToView: mat4x4<f32>,
    viewToClip: mat4x4<f32>,
}

@group(0) @binding(0) var<uniform> transforms: Transforms;
@group(0) @binding(1) var diffuseMap_texture: texture_2d<f32>;
@group(0) @binding(2) var diffuseMap_sampler: sampler;

struct VertexOutput {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@vertex
fn vs_main(@location(0) position: vec3<f32>, @location(1) texcoord: vec2<f32>) -> VertexOutput {
    let clip = transforms.viewToClip * transforms.worldToView * transforms.modelToWorld * vec4(position, 1.0);
    return VertexOutput(clip, texcoord);
}

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    return textureSample(diffuseMap_texture, diffuseMap_sampler, in.uv);
}
