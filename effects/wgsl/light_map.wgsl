// light_map.wgsl -- light mapping, the WGSL twin of light_map.vert/light_map.frag.
//
// The base texture at the first set of coordinates (it may repeat), the light map at the
// mesh's light-map layout (TexCoord1), multiplied: lighting baked ahead of time costs one more
// lookup. effectc binds `baseMap_*` and `lightMap_*` to the effect's units 0 and 1 by name.

struct Transforms {
    modelToWorld: mat4x4<f32>,
    worldToView: mat4x4<f32>,
    viewToClip: mat4x4<f32>,
}

@group(0) @binding(0) var<uniform> transforms: Transforms;
@group(0) @binding(1) var baseMap_texture: texture_2d<f32>;
@group(0) @binding(2) var baseMap_sampler: sampler;
@group(0) @binding(3) var lightMap_texture: texture_2d<f32>;
@group(0) @binding(4) var lightMap_sampler: sampler;

struct VertexOutput {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
    @location(1) lightUv: vec2<f32>,
}

@vertex
fn vs_main(
    @location(0) position: vec3<f32>,
    @location(1) texcoord: vec2<f32>,
    @location(2) lightcoord: vec2<f32>,
) -> VertexOutput {
    // The products in the GLSL's order, so both round alike.
    let clip = transforms.viewToClip * transforms.worldToView * transforms.modelToWorld * vec4(position, 1.0);
    return VertexOutput(clip, texcoord, lightcoord);
}

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    let base = textureSample(baseMap_texture, baseMap_sampler, in.uv);
    let light = textureSample(lightMap_texture, lightMap_sampler, in.lightUv).rgb;
    return vec4(base.rgb * light, base.a);
}
