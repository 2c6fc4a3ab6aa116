// multitexture_light.wgsl -- day texture where lit, night texture where unlit, switched by a
// smoothstep of the diffuse light of two lights, the WGSL twin of multitexture_light.vert/.frag
// (read those for the math).
//
// One module with both entry points. effectc binds `dayMap_*` and `nightMap_*` to the effect
// textures of those names and the members of `Uniforms` to the effect's uniforms by name; the
// @group/@binding numbers written here are moved to the effect's binding model.

// The vertex stage's uniforms, then those the fragment stage adds, in the GLSL declaration order.
struct Uniforms {
    modelToWorld: mat4x4<f32>,
    worldToView: mat4x4<f32>,
    viewToClip: mat4x4<f32>,
    lightPosition0: vec3<f32>,    // world space
    lightPosition1: vec3<f32>,    // world space
    lightColor0: vec3<f32>,
    lightColor1: vec3<f32>,
    transitionWidth: f32,         // width of the twilight band, in luminance
}

@group(0) @binding(0) var<uniform> uniforms: Uniforms;
@group(0) @binding(1) var dayMap_texture: texture_2d<f32>;
@group(0) @binding(2) var dayMap_sampler: sampler;
@group(0) @binding(3) var nightMap_texture: texture_2d<f32>;
@group(0) @binding(4) var nightMap_sampler: sampler;

struct VertexOutput {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
    @location(1) worldPosition: vec3<f32>,
    @location(2) worldNormal: vec3<f32>,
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
fn vs_main(
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) texcoord: vec2<f32>,
) -> VertexOutput {
    let wp = uniforms.modelToWorld * vec4(position, 1.0);

    var output: VertexOutput;
    output.uv = texcoord;
    output.worldPosition = wp.xyz;
    output.worldNormal = transpose(inverse3x3(mat3Of(uniforms.modelToWorld))) * normal;
    output.clip = uniforms.viewToClip * uniforms.worldToView * wp;
    return output;
}

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    let N = normalize(in.worldNormal);
    let L0 = normalize(uniforms.lightPosition0 - in.worldPosition);
    let L1 = normalize(uniforms.lightPosition1 - in.worldPosition);

    let E = max(dot(N, L0), 0.0) * uniforms.lightColor0
          + max(dot(N, L1), 0.0) * uniforms.lightColor1;
    let lit = dot(E, vec3(0.2126, 0.7152, 0.0722));   // Rec. 709 luminance

    // max() keeps smoothstep's edges ordered (edge0 < edge1) even if the width is set to 0.
    let w = smoothstep(0.0, max(uniforms.transitionWidth, 1e-4), lit);

    let day = textureSample(dayMap_texture, dayMap_sampler, in.uv).rgb * E;
    let night = textureSample(nightMap_texture, nightMap_sampler, in.uv).rgb;
    return vec4(mix(night, day, w), 1.0);
}
