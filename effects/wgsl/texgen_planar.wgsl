// texgen_planar.wgsl -- planar (GL_OBJECT_LINEAR) texture-coordinate generation,
// u = dot(vec4(p, 1), planeS), v = dot(vec4(p, 1), planeT), the WGSL twin of
// texgen_planar.vert/texgen_planar.frag (read those for the math).
//
// One module with both entry points. effectc binds `diffuseMap_texture` and `diffuseMap_sampler`
// to the effect texture `diffuseMap` and the members of `Uniforms` to the effect's uniforms by
// name; the @group/@binding numbers written here are moved to the effect's binding model.

struct Uniforms {
    modelToWorld: mat4x4<f32>,
    worldToView: mat4x4<f32>,
    viewToClip: mat4x4<f32>,
    planeS: vec4<f32>,
    planeT: vec4<f32>,
}

@group(0) @binding(0) var<uniform> uniforms: Uniforms;
@group(0) @binding(1) var diffuseMap_texture: texture_2d<f32>;
@group(0) @binding(2) var diffuseMap_sampler: sampler;

struct VertexOutput {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@vertex
fn vs_main(@location(0) position: vec3<f32>) -> VertexOutput {
    let p = vec4(position, 1.0);
    var output: VertexOutput;
    output.uv = vec2(dot(p, uniforms.planeS), dot(p, uniforms.planeT));
    output.clip = uniforms.viewToClip * uniforms.worldToView * uniforms.modelToWorld * p;
    return output;
}

// The generated uv runs past [0, 1]; the sampler repeats.
@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    return vec4(textureSample(diffuseMap_texture, diffuseMap_sampler, in.uv).rgb, 1.0);
}
