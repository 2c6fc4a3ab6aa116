// gloss_map.wgsl -- Blinn-Phong lighting with the specular strength from a gloss map (feature
// GLOSS) or a constant, the WGSL twin of gloss_map.vert/gloss_map.frag (read those for the math).
//
// One module with both entry points. effectc binds `diffuseMap_*` and `glossMap_*` to the effect
// textures of those names and the members of `Uniforms` to the effect's uniforms by name; the
// @group/@binding numbers written here are moved to the effect's binding model.
//
// WGSL has no preprocessor: the GLSL's `#ifdef GLOSS` becomes the pipeline-overridable constant
// GLOSS below, which effectc sets for the variant. glossMap is sampled only when it is true,
// specularStrength is read only when it is false. SHADOW likewise: the shadow map and the
// light's view are read only when it is true.

override GLOSS: bool = false;
override SHADOW: bool = false;

// The vertex stage's uniforms, then those the fragment stage adds, in the GLSL declaration order
// (specularStrength is declared, in the #else branch, before shininess).
struct Uniforms {
    modelToWorld: mat4x4<f32>,
    worldToView: mat4x4<f32>,
    viewToClip: mat4x4<f32>,
    specularStrength: f32,        // constant specular strength (used only without GLOSS)
    shininess: f32,               // Blinn-Phong exponent
    cameraPosition: vec3<f32>,    // world space
    lightPosition0: vec3<f32>,    // world space
    lightColor0: vec3<f32>,
    lightWorldToClip: mat4x4<f32>,  // light 0's view (WebGPU clip depth; SHADOW only)
    shadowBias: f32,              // depth offset against self-shadowing (SHADOW only)
    shadowTexel: vec2<f32>,       // one texel of the shadow map (SHADOW only)
}

@group(0) @binding(0) var<uniform> uniforms: Uniforms;
@group(0) @binding(1) var diffuseMap_texture: texture_2d<f32>;
@group(0) @binding(2) var diffuseMap_sampler: sampler;
@group(0) @binding(3) var glossMap_texture: texture_2d<f32>;   // red channel = specular strength (GLOSS only)
@group(0) @binding(4) var glossMap_sampler: sampler;
@group(0) @binding(5) var shadowMap_texture: texture_depth_2d;   // light 0's depth (SHADOW only)
@group(0) @binding(6) var shadowMap_sampler: sampler_comparison;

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

// The same vertex stage for both variants.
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

const ambient: f32 = 0.05;   // a little constant fill light

// How much of light 0 reaches world point p: four comparisons half a texel apart, averaged
// (PCF); outside the light's view, lit. The light's clip depth is WebGPU's (0 to 1), so only x
// and y are moved from NDC to texture coordinates.
fn lightReaches(p: vec3<f32>) -> f32 {
    let c = uniforms.lightWorldToClip * vec4(p, 1.0);
    let ndc = c.xyz / c.w;
    let q = vec3(ndc.xy * 0.5 + 0.5, ndc.z);
    let reference = q.z - uniforms.shadowBias;
    let t = uniforms.shadowTexel;
    let sum = textureSampleCompareLevel(shadowMap_texture, shadowMap_sampler, q.xy + vec2(-0.5, -0.5) * t, reference)
            + textureSampleCompareLevel(shadowMap_texture, shadowMap_sampler, q.xy + vec2(0.5, -0.5) * t, reference)
            + textureSampleCompareLevel(shadowMap_texture, shadowMap_sampler, q.xy + vec2(-0.5, 0.5) * t, reference)
            + textureSampleCompareLevel(shadowMap_texture, shadowMap_sampler, q.xy + vec2(0.5, 0.5) * t, reference);
    let inside = c.w > 0.0 && all(q >= vec3(0.0)) && all(q <= vec3(1.0));
    return select(1.0, sum * 0.25, inside);
}

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    let N = normalize(in.worldNormal);
    let L = normalize(uniforms.lightPosition0 - in.worldPosition);
    let V = normalize(uniforms.cameraPosition - in.worldPosition);
    let H = normalize(L + V);

    let albedo = textureSample(diffuseMap_texture, diffuseMap_sampler, in.uv).rgb;

    // An override is uniform, so sampling inside this branch is in uniform control flow.
    var k: f32;
    if GLOSS {
        k = textureSample(glossMap_texture, glossMap_sampler, in.uv).r;
    } else {
        k = uniforms.specularStrength;
    }

    let NdotL = max(dot(N, L), 0.0);
    // GLSL: `NdotL > 0.0 ? pow(...) : 0.0`
    let spec = select(0.0, pow(max(dot(N, H), 0.0), uniforms.shininess), NdotL > 0.0);

    var lit = 1.0;
    if SHADOW {
        lit = lightReaches(in.worldPosition);
    }

    let colour = ambient * albedo
               + lit * (albedo * uniforms.lightColor0 * NdotL
                        + k * uniforms.lightColor0 * spec);
    return vec4(colour, 1.0);
}
