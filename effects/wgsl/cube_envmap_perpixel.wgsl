// cube_envmap_perpixel.wgsl -- cube-map mirror reflection, reflection vector computed per
// FRAGMENT in world space, the WGSL twin of cube_envmap_perpixel.vert/.frag (read those for the
// math).
//
// One module with both entry points. effectc binds `environment_texture` and
// `environment_sampler` to the effect's cube texture `environment` and the members of `Uniforms`
// to the effect's uniforms by name; the @group/@binding numbers are moved to its binding model.

// The vertex stage's uniforms, then the one the fragment stage adds, as in the GLSL twin.
struct Uniforms {
    modelToWorld: mat4x4<f32>,
    worldToView: mat4x4<f32>,
    viewToClip: mat4x4<f32>,
    cameraPosition: vec3<f32>,    // world space
}

@group(0) @binding(0) var<uniform> uniforms: Uniforms;
@group(0) @binding(1) var environment_texture: texture_cube<f32>;
@group(0) @binding(2) var environment_sampler: sampler;

struct VertexOutput {
    @builtin(position) clip: vec4<f32>,
    @location(0) worldPosition: vec3<f32>,
    @location(1) worldNormal: vec3<f32>,   // not unit length after interpolation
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
    let wp = uniforms.modelToWorld * vec4(position, 1.0);

    var output: VertexOutput;
    output.worldPosition = wp.xyz;
    output.worldNormal = transpose(inverse3x3(mat3Of(uniforms.modelToWorld))) * normal;
    output.clip = uniforms.viewToClip * uniforms.worldToView * wp;
    return output;
}

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    let N = normalize(in.worldNormal);
    let I = normalize(in.worldPosition - uniforms.cameraPosition);   // eye -> surface
    let R = reflect(I, N);
    return vec4(textureSample(environment_texture, environment_sampler, R).rgb, 1.0);
}
