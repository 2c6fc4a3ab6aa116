// skybox.wgsl -- cube-map sky at the far plane with a rotation-only view, the WGSL twin of
// skybox.vert/skybox.frag (read those for the two tricks: `view: RotationOnly` and p.xyww).
//
// One module with both entry points. effectc binds `skybox_texture` and `skybox_sampler` to the
// effect's cube texture `skybox` and the members of `Uniforms` to the effect's uniforms by name;
// the @group/@binding numbers written here are moved to the effect's binding model.

struct Uniforms {
    worldToView: mat4x4<f32>,   // rotation only (view: RotationOnly)
    viewToClip: mat4x4<f32>,
}

@group(0) @binding(0) var<uniform> uniforms: Uniforms;
@group(0) @binding(1) var skybox_texture: texture_cube<f32>;
@group(0) @binding(2) var skybox_sampler: sampler;

struct VertexOutput {
    @builtin(position) clip: vec4<f32>,
    @location(0) direction: vec3<f32>,   // cube-map lookup direction
}

@vertex
fn vs_main(@location(0) position: vec3<f32>) -> VertexOutput {
    var output: VertexOutput;
    output.direction = position;
    let p = uniforms.viewToClip * uniforms.worldToView * vec4(position, 1.0);
    // z = w -> depth 1.0 after the divide; in WebGPU's clip space (0 <= z <= w) as in GL's.
    output.clip = p.xyww;
    return output;
}

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    return vec4(textureSample(skybox_texture, skybox_sampler, in.direction).rgb, 1.0);
}
