// sphere_envmap.wgsl -- sphere-map mirror reflection (GL_SPHERE_MAP style) computed per fragment
// in eye space, the WGSL twin of sphere_envmap.vert/sphere_envmap.frag (read those for the math).
//
// One module with both entry points. effectc binds `sphereMap_texture` and `sphereMap_sampler`
// to the effect texture `sphereMap` and the members of `Uniforms` to the effect's uniforms by
// name; the @group/@binding numbers written here are moved to the effect's binding model.

struct Uniforms {
    modelToWorld: mat4x4<f32>,
    worldToView: mat4x4<f32>,
    viewToClip: mat4x4<f32>,
}

@group(0) @binding(0) var<uniform> uniforms: Uniforms;
@group(0) @binding(1) var sphereMap_texture: texture_2d<f32>;
@group(0) @binding(2) var sphereMap_sampler: sampler;

struct VertexOutput {
    @builtin(position) clip: vec4<f32>,
    @location(0) viewPosition: vec3<f32>,   // eye space; the eye sits at the origin
    @location(1) viewNormal: vec3<f32>,     // eye space, renormalised per fragment
}

// mat3(m) of GLSL: the upper-left 3x3 part of a 4x4 matrix.
fn mat3Of(m: mat4x4<f32>) -> mat3x3<f32> {
    return mat3x3<f32>(m[0].xyz, m[1].xyz, m[2].xyz);
}

// WGSL has no inverse(): the cofactor inverse of a 3x3 matrix, adjugate / determinant, with the
// same arithmetic as the helper naga writes for the GLSL twin's inverse(mat3(...)).
fn inverse3x3(m: mat3x3<f32>) -> mat3x3<f32> {
    let adj = mat3x3<f32>(
        vec3<f32>(  (m[1][1] * m[2][2] - m[2][1] * m[1][2]),
                   -(m[0][1] * m[2][2] - m[2][1] * m[0][2]),
                    (m[0][1] * m[1][2] - m[1][1] * m[0][2])),
        vec3<f32>( -(m[1][0] * m[2][2] - m[2][0] * m[1][2]),
                    (m[0][0] * m[2][2] - m[2][0] * m[0][2]),
                   -(m[0][0] * m[1][2] - m[1][0] * m[0][2])),
        vec3<f32>(  (m[1][0] * m[2][1] - m[2][0] * m[1][1]),
                   -(m[0][0] * m[2][1] - m[2][0] * m[0][1]),
                    (m[0][0] * m[1][1] - m[1][0] * m[0][1])),
    );
    let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    return adj * (1.0 / det);
}

@vertex
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>) -> VertexOutput {
    let modelToView = uniforms.worldToView * uniforms.modelToWorld;
    let vp = modelToView * vec4(position, 1.0);

    var output: VertexOutput;
    output.viewPosition = vp.xyz;
    output.viewNormal = transpose(inverse3x3(mat3Of(modelToView))) * normal;
    output.clip = uniforms.viewToClip * vp;
    return output;
}

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    let u = normalize(in.viewPosition);
    let n = normalize(in.viewNormal);
    let r = reflect(u, n);

    let m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
    let uv = r.xy / max(m, 1e-6) + 0.5;   // m -> 0 is the singular rim direction

    return vec4(textureSample(sphereMap_texture, sphereMap_sampler, uv).rgb, 1.0);
}
