// texgen_spherical.wgsl -- latitude/longitude texture-coordinate generation from the model's
// origin, u = atan(y, x) / 2pi + 0.5, v = asin(clamp(z / R, -1, 1)) / pi + 0.5, with the
// longitude seam removed by a second, shifted u (Tarini 2011); the WGSL twin of
// texgen_spherical.vert/.frag (read those for the math, the guards and the poles).
//
// One module with both entry points. effectc binds `diffuseMap_texture` and `diffuseMap_sampler`
// to the effect texture `diffuseMap` and the members of `Uniforms` to the effect's uniforms by
// name; the @group/@binding numbers written here are moved to the effect's binding model.

struct Uniforms {
    modelToWorld: mat4x4<f32>,
    worldToView: mat4x4<f32>,
    viewToClip: mat4x4<f32>,
}

@group(0) @binding(0) var<uniform> uniforms: Uniforms;
@group(0) @binding(1) var diffuseMap_texture: texture_2d<f32>;
@group(0) @binding(2) var diffuseMap_sampler: sampler;

struct VertexOutput {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,      // (u, v), seam at longitude +-pi
    @location(1) uAlt: f32,          // u with its seam moved to longitude 0
    @location(2) modelPosition: vec3<f32>,   // read with PER_FRAGMENT only
}

const PI: f32 = 3.14159265358979;

// The GLSL's `#ifdef PER_FRAGMENT` (the mapping per fragment from the interpolated position)
// as an override, which effectc sets for the variant.
override PER_FRAGMENT: bool = false;

@vertex
fn vs_main(@location(0) position: vec3<f32>) -> VertexOutput {
    let R = max(length(position), 1e-8);
    // GLSL's two-argument atan(y, x) is WGSL's atan2(y, x).
    let u = atan2(position.y, position.x) / (2.0 * PI) + 0.5;
    let v = asin(clamp(position.z / R, -1.0, 1.0)) / PI + 0.5;

    var output: VertexOutput;
    output.uv = vec2(u, v);
    output.uAlt = fract(u + 0.5) - 0.5;
    output.modelPosition = position;
    output.clip = uniforms.viewToClip * uniforms.worldToView * uniforms.modelToWorld
                * vec4(position, 1.0);
    return output;
}

// Sample with whichever of u / uAlt varies less on screen, i.e. has no seam in this triangle.
@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    var st = in.uv;
    var stAlt = in.uAlt;
    if PER_FRAGMENT {
        let R = max(length(in.modelPosition), 1e-8);
        let lon = atan2(in.modelPosition.y, in.modelPosition.x) / (2.0 * PI) + 0.5;
        st = vec2(lon, asin(clamp(in.modelPosition.z / R, -1.0, 1.0)) / PI + 0.5);
        stAlt = fract(lon + 0.5) - 0.5;
    }
    // All derivatives first, in uniform control flow (GLSL dFdx/dFdy -> WGSL dpdx/dpdy; an
    // override is uniform).
    let dx = dpdx(st);
    let dy = dpdy(st);
    let dxAlt = dpdx(stAlt);
    let dyAlt = dpdy(stAlt);

    // The GLSL's `useAlt ? a : b` is select(b, a, useAlt).
    let useAlt = abs(dxAlt) + abs(dyAlt) < abs(dx.x) + abs(dy.x);
    let u = select(st.x, stAlt, useAlt);
    let gx = vec2(select(dx.x, dxAlt, useAlt), dx.y);
    let gy = vec2(select(dy.x, dyAlt, useAlt), dy.y);

    // textureGrad -> textureSampleGrad, with the derivatives of the chosen coordinate.
    let colour = textureSampleGrad(diffuseMap_texture, diffuseMap_sampler, vec2(u, st.y), gx, gy);
    return vec4(colour.rgb, 1.0);
}
