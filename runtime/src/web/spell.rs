//! WebGPU's JavaScript spelling of what the runtime makes with wgpu: render pipelines (as
//! [`Pipeline`](crate::render::Pipeline) builds them from a bundle) and samplers (as
//! [`Samplers`](crate::render::Samplers) makes them from sampler states), for pages that replay
//! a scene and for the tests that hand pipelines to Chromium.
//!
//! Consumes bundles and sampler states; produces `serde_json` values.

use effectc_compiler::Bundle;
use effectc_compiler::Stage;
use effectc_compiler::effect::{
    BlendMode, CompareFunction, CullMode, SamplerState, TextureKind, WrapMode,
};
use serde_json::{Value, json};

/// The runtime's stride for every vertex buffer: one stream of four floats per attribute.
pub const ATTRIBUTE_STRIDE: u64 = crate::mesh::ATTRIBUTE_STRIDE;
use crate::mesh::MAX_VERTEX_BUFFERS;

/// The render pipeline the runtime builds for `bundle` ([`Pipeline::new`](crate::render::Pipeline)),
/// drawing into an RGBA8 target (`rgba8unorm-srgb` where `srgb`) with `samples` samples per
/// pixel, in WebGPU's JavaScript spelling. `module` names the module for one of the bundle's
/// WGSL files.
///
/// # Errors
/// The bundle lacks a vertex or a fragment shader.
pub fn pipeline(
    name: &str,
    bundle: &Bundle,
    samples: u32,
    srgb: bool,
    module: impl Fn(&str) -> String,
) -> Result<Value, String> {
    let shader = |stage: Stage| {
        bundle
            .shaders
            .iter()
            .find(|s| s.stage == stage)
            .ok_or_else(|| format!("the bundle has no {stage:?} shader"))
    };
    let (vertex, fragment) = (shader(Stage::Vertex)?, shader(Stage::Fragment)?);
    // The runtime makes every binding visible to both stages.
    let visibility = json!(["vertex", "fragment"]);
    // (group, entry), as the runtime groups the bundle's slots.
    let mut entries: Vec<(u32, Value)> = bundle
        .uniform_block
        .iter()
        .map(|u| {
            (
                u.slot.group,
                json!({
                    "binding": u.slot.binding,
                    "visibility": visibility,
                    "buffer": { "type": "uniform", "minBindingSize": u.size },
                }),
            )
        })
        .collect();
    for t in &bundle.textures {
        let dimension = match t.kind {
            TextureKind::Tex2D | TextureKind::Depth2D => "2d",
            TextureKind::Cube | TextureKind::DepthCube => "cube",
            TextureKind::Tex2DArray | TextureKind::Depth2DArray => "2d-array",
        };
        let (sample_type, sampler) = if t.kind.is_depth() {
            ("depth", "comparison")
        } else {
            ("float", "filtering")
        };
        entries.push((
            t.texture.group,
            json!({
                "binding": t.texture.binding,
                "visibility": visibility,
                "texture": { "sampleType": sample_type, "viewDimension": dimension, "multisampled": false },
            }),
        ));
        entries.push((
            t.sampler.group,
            json!({
                "binding": t.sampler.binding,
                "visibility": visibility,
                "sampler": { "type": sampler },
            }),
        ));
    }
    // One layout per group up to the highest, at least the binding model's two.
    let groups = entries.iter().map(|(g, _)| g + 1).max().unwrap_or(0).max(2);
    let layouts: Vec<Value> = (0..groups)
        .map(|g| {
            let group: Vec<&Value> = entries
                .iter()
                .filter(|(eg, _)| *eg == g)
                .map(|(_, e)| e)
                .collect();
            json!({ "entries": group })
        })
        .collect();
    // wgpu's `Float32x3` is WebGPU's `float32x3`.
    let attribute = |input: &effectc_compiler::bundle::VertexInput, offset: u64| {
        json!({
            "format": input.format.name().to_lowercase(),
            "offset": offset,
            "shaderLocation": input.location,
        })
    };
    let inputs = &bundle.vertex_inputs;
    // More inputs than WebGPU has vertex buffers: one interleaved buffer (as the runtime).
    let buffers: Vec<Value> = if inputs.len() > MAX_VERTEX_BUFFERS {
        vec![json!({
            "arrayStride": ATTRIBUTE_STRIDE * inputs.len() as u64,
            "stepMode": "vertex",
            "attributes": (0u64..)
                .zip(inputs)
                .map(|(i, input)| attribute(input, i * ATTRIBUTE_STRIDE))
                .collect::<Vec<_>>(),
        })]
    } else {
        inputs
            .iter()
            .map(|input| {
                json!({
                    "arrayStride": ATTRIBUTE_STRIDE,
                    "stepMode": "vertex",
                    "attributes": [attribute(input, 0)],
                })
            })
            .collect()
    };
    let render = &bundle.render;
    // As in the runtime: GL disables depth writes together with the depth test.
    let (depth_compare, depth_write) = if render.depth_test {
        (compare(render.depth_compare), render.depth_write)
    } else {
        ("always", false)
    };
    let cull = match render.cull {
        CullMode::None => "none",
        CullMode::Front => "front",
        CullMode::Back => "back",
    };
    let mut target = json!({ "format": color_format(srgb), "writeMask": 0xF });
    if let Some(blend) = blend(render.blend) {
        target["blend"] = blend;
    }
    Ok(json!({
        "name": name,
        "bindGroupLayouts": layouts,
        "vertex": {
            "module": module(&vertex.wgsl),
            "entryPoint": vertex.entry_point,
            "buffers": buffers,
        },
        "fragment": {
            "module": module(&fragment.wgsl),
            "entryPoint": fragment.entry_point,
            "targets": [target],
        },
        "primitive": { "topology": "triangle-list", "frontFace": "ccw", "cullMode": cull },
        // The runtime's depth attachment is always there, in Depth32Float.
        "depthStencil": {
            "format": "depth32float",
            "depthWriteEnabled": depth_write,
            "depthCompare": depth_compare,
        },
        "multisample": { "count": samples },
    }))
}

/// The runtime's blend states (wgpu's `ALPHA_BLENDING`, `PREMULTIPLIED_ALPHA_BLENDING` and its
/// own additive one) in WebGPU's spelling.
fn blend(mode: BlendMode) -> Option<Value> {
    let component =
        |src: &str, dst: &str| json!({ "srcFactor": src, "dstFactor": dst, "operation": "add" });
    // wgpu's `BlendComponent::OVER`.
    let over = component("one", "one-minus-src-alpha");
    match mode {
        BlendMode::Opaque => None,
        BlendMode::Alpha => Some(json!({
            "color": component("src-alpha", "one-minus-src-alpha"),
            "alpha": over,
        })),
        BlendMode::Premultiplied => Some(json!({ "color": over, "alpha": over })),
        BlendMode::Additive => Some(json!({ "color": component("one", "one"), "alpha": over })),
    }
}

/// A frame's colour format in WebGPU's spelling.
pub fn color_format(srgb: bool) -> &'static str {
    if srgb {
        "rgba8unorm-srgb"
    } else {
        "rgba8unorm"
    }
}

pub fn compare(function: CompareFunction) -> &'static str {
    match function {
        CompareFunction::Never => "never",
        CompareFunction::Less => "less",
        CompareFunction::Equal => "equal",
        CompareFunction::LessEqual => "less-equal",
        CompareFunction::Greater => "greater",
        CompareFunction::NotEqual => "not-equal",
        CompareFunction::GreaterEqual => "greater-equal",
        CompareFunction::Always => "always",
    }
}

/// A sampler state as the runtime makes it ([`sampling`](crate::sampling::sampling)), as a
/// `GPUSamplerDescriptor`.
pub fn sampler(s: &SamplerState) -> Value {
    let d = crate::sampling::sampling(s);
    let address = |w: WrapMode| match w {
        WrapMode::Repeat => "repeat",
        WrapMode::MirroredRepeat => "mirror-repeat",
        WrapMode::ClampToEdge => "clamp-to-edge",
    };
    let filter = |linear: bool| if linear { "linear" } else { "nearest" };
    let mut v = json!({
        "addressModeU": address(d.wrap[0]),
        "addressModeV": address(d.wrap[1]),
        "addressModeW": address(d.wrap[2]),
        "magFilter": filter(d.mag_linear),
        "minFilter": filter(d.min_linear),
        "mipmapFilter": filter(d.mipmap_linear),
        "lodMinClamp": d.lod_min,
        "lodMaxClamp": d.lod_max,
        "maxAnisotropy": d.anisotropy,
    });
    if let Some(c) = d.compare {
        v["compare"] = json!(compare(c));
    }
    v
}
