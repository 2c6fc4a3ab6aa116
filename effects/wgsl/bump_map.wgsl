// bump_map.wgsl -- height-map bump mapping in tangent space with one diffuse light, the WGSL
// twin of bump_map.vert/bump_map.frag (read those for the math: TBN frame, central differences).
//
// One module with both entry points. effectc binds `diffuseMap_*` and `heightMap_*` to the effect
// textures of those names and the members of `Uniforms` to the effect's uniforms by name; the
// @group/@binding numbers written here are moved to the effect's binding model.

// The vertex stage's uniforms, then those the fragment stage adds, in the GLSL declaration order,
// so that the block has the GLSL twin's layout.
struct Uniforms {
    modelToWorld: mat4x4<f32>,
    worldToView: mat4x4<f32>,
    viewToClip: mat4x4<f32>,
    bumpScale: f32,               // height units per texel
    lightPosition0: vec3<f32>,    // world space
    lightColor0: vec3<f32>,
}

@group(0) @binding(0) var<uniform> uniforms: Uniforms;
@group(0) @binding(1) var diffuseMap_texture: texture_2d<f32>;
@group(0) @binding(2) var diffuseMap_sampler: sampler;
@group(0) @binding(3) var heightMap_texture: texture_2d<f32>;   // red channel = height in [0, 1]
@group(0) @binding(4) var heightMap_sampler: sampler;

struct VertexOutput {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
    @location(1) worldPosition: vec3<f32>,
    @location(2) worldNormal: vec3<f32>,
    @location(3) worldTangent: vec4<f32>,   // xyz = world tangent, w = handedness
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
    @location(3) tangent: vec4<f32>,        // xyz = tangent along +u, w = handedness (+1 / -1)
) -> VertexOutput {
    let wp = uniforms.modelToWorld * vec4(position, 1.0);
    let m = mat3Of(uniforms.modelToWorld);

    var output: VertexOutput;
    output.uv = texcoord;
    output.worldPosition = wp.xyz;
    output.worldNormal = transpose(inverse3x3(m)) * normal;
    // A mirroring modelToWorld flips the handedness once more (GLSL: `det < 0.0 ? -1.0 : 1.0`).
    let mirror = select(1.0, -1.0, determinant(m) < 0.0);
    output.worldTangent = vec4(m * tangent.xyz, tangent.w * mirror);
    output.clip = uniforms.viewToClip * uniforms.worldToView * wp;
    return output;
}

const ambient: f32 = 0.05;

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    // --- tangent-space normal from the height map -------------------------------------------
    // textureDimensions (GLSL textureSize) of the base level gives the texel size.
    let texel = 1.0 / vec2<f32>(textureDimensions(heightMap_texture, 0));
    let hL = textureSample(heightMap_texture, heightMap_sampler, in.uv - vec2(texel.x, 0.0)).r;
    let hR = textureSample(heightMap_texture, heightMap_sampler, in.uv + vec2(texel.x, 0.0)).r;
    let hD = textureSample(heightMap_texture, heightMap_sampler, in.uv - vec2(0.0, texel.y)).r;
    let hU = textureSample(heightMap_texture, heightMap_sampler, in.uv + vec2(0.0, texel.y)).r;
    let dhdu = 0.5 * (hR - hL);
    let dhdv = 0.5 * (hU - hD);
    let nTangent = normalize(vec3(-uniforms.bumpScale * dhdu, -uniforms.bumpScale * dhdv, 1.0));

    // --- orthonormal TBN frame in world space -----------------------------------------------
    let N = normalize(in.worldNormal);
    let T = normalize(in.worldTangent.xyz - N * dot(N, in.worldTangent.xyz));
    let B = cross(N, T) * in.worldTangent.w;
    let n = normalize(mat3x3<f32>(T, B, N) * nTangent);

    // --- Lambert lighting -------------------------------------------------------------------
    let L = normalize(uniforms.lightPosition0 - in.worldPosition);
    let albedo = textureSample(diffuseMap_texture, diffuseMap_sampler, in.uv).rgb;
    let colour = ambient * albedo + albedo * uniforms.lightColor0 * max(dot(n, L), 0.0);
    return vec4(colour, 1.0);
}
