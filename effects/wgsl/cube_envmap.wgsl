// cube_envmap.wgsl -- cube-map mirror reflection, reflection vector computed per VERTEX in world
// space, the WGSL twin of cube_envmap.vert/cube_envmap.frag (read those for the math).
//
// One module with both entry points. effectc binds `environment_texture` and
// `environment_sampler` to the effect's cube texture `environment` and the members of `Uniforms`
// to the effect's uniforms by name; the @group/@binding numbers are moved to its binding model.

struct Uniforms {
    modelToWorld: mat4x4<f32>,
    worldToView: mat4x4<f32>,
    viewToClip: mat4x4<f32>,
}

@group(0) @binding(0) var<uniform> uniforms: Uniforms;
@group(0) @binding(1) var environment_texture: texture_cube<f32>;
@group(0) @binding(2) var environment_sampler: sampler;

struct VertexOutput {
    @builtin(position) clip: vec4<f32>,
    @location(0) reflection: vec3<f32>,   // world-space reflection vector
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
    let worldPosition = uniforms.modelToWorld * vec4(position, 1.0);

    // view -> world for directions, and the camera position in world space (no cameraPosition
    // uniform: the camera is the point worldToView maps to the origin)
    let viewToWorldDir = inverse3x3(mat3Of(uniforms.worldToView));
    let cameraWorld = -(viewToWorldDir * uniforms.worldToView[3].xyz);

    let normalMatrix = transpose(inverse3x3(mat3Of(uniforms.modelToWorld)));
    let N = normalize(normalMatrix * normal);
    let I = normalize(worldPosition.xyz - cameraWorld);   // eye -> surface

    var output: VertexOutput;
    output.reflection = reflect(I, N);
    output.clip = uniforms.viewToClip * uniforms.worldToView * worldPosition;
    return output;
}

// The cube lookup uses only the direction, so the interpolated vector needs no normalize().
@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    return vec4(textureSample(environment_texture, environment_sampler, in.reflection).rgb, 1.0);
}
