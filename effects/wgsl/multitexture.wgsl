// multitexture.wgsl -- two textures blended by mix(a, b, 0.5 + 0.5 * sin(position.z *
// frequency)) of the model-space position, the WGSL twin of multitexture.vert/multitexture.frag
// (read those for the math).
//
// One module with both entry points. effectc binds `baseMap_*` and `detailMap_*` to the effect
// textures of those names and the members of `Uniforms` to the effect's uniforms by name; the
// @group/@binding numbers written here are moved to the effect's binding model.

// The vertex stage's uniforms, then those the fragment stage adds, as in the GLSL twin.
struct Uniforms {
    modelToWorld: mat4x4<f32>,
    worldToView: mat4x4<f32>,
    viewToClip: mat4x4<f32>,
    frequency: f32,       // radians per model unit along z
    detailScale: f32,     // tiling factor of the detail map
}

@group(0) @binding(0) var<uniform> uniforms: Uniforms;
@group(0) @binding(1) var baseMap_texture: texture_2d<f32>;
@group(0) @binding(2) var baseMap_sampler: sampler;
@group(0) @binding(3) var detailMap_texture: texture_2d<f32>;
@group(0) @binding(4) var detailMap_sampler: sampler;

struct VertexOutput {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
    @location(1) modelPosition: vec3<f32>,   // model space, drives the blend
}

@vertex
fn vs_main(@location(0) position: vec3<f32>, @location(1) texcoord: vec2<f32>) -> VertexOutput {
    var output: VertexOutput;
    output.uv = texcoord;
    output.modelPosition = position;
    output.clip = uniforms.viewToClip * uniforms.worldToView * uniforms.modelToWorld
                * vec4(position, 1.0);
    return output;
}

// The sine is evaluated per fragment (see multitexture.vert for why).
@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    let a = textureSample(baseMap_texture, baseMap_sampler, in.uv);
    let b = textureSample(detailMap_texture, detailMap_sampler, in.uv * uniforms.detailScale);
    let w = 0.5 + 0.5 * sin(in.modelPosition.z * uniforms.frequency);
    return vec4(mix(a, b, w).rgb, 1.0);
}
