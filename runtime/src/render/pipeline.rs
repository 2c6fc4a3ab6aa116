//! Pipelines: an [`Effect`] made into a wgpu render pipeline for one target. The bind group
//! layouts come from the bundle's tables (group 0 the uniform block, group 1 a texture and a
//! sampler per unit), the vertex buffers from its inputs (one per input, fed by semantic), the
//! render state (depth, cull, blend) from the effect.
//!
//! Consumes an [`Effect`], a [`Via`] and a [`Target`]; produces a [`Pipeline`].

use std::sync::Arc;

use effectc_compiler::Stage;
use effectc_compiler::effect::{AttributeSemantic, BlendMode, CullMode};

use super::Via;
use super::samplers::compare;
use super::target::{ColorFormat, DEPTH_FORMAT, Target};
use crate::Gpu;
use crate::effect::Effect;
use crate::error::{Error, Result};
use crate::mesh::{ATTRIBUTE_STRIDE, MAX_VERTEX_BUFFERS, input_semantic};

/// A render pipeline for one effect and one target format.
pub struct Pipeline {
    pub effect: Arc<Effect>,
    pub(super) pipeline: wgpu::RenderPipeline,
    /// One layout per bind group, by group number (with the binding model: group 0 the
    /// uniform block, group 1 a texture and a sampler per unit; an effect that keeps a WGSL or
    /// SPIR-V stage's own bindings has whatever groups its bundle lists).
    pub(super) layouts: Vec<wgpu::BindGroupLayout>,
    /// Semantic of each vertex buffer slot, in slot order (of each interleaved stream, when
    /// `packed`).
    pub inputs: Vec<AttributeSemantic>,
    /// Whether its inputs are more than WebGPU's vertex buffers, read from one interleaved
    /// buffer ([`GpuMesh::upload_for`](super::GpuMesh::upload_for)).
    pub packed: bool,
    /// Whether its draws sRGB-encode their output (the target's setting, or the effect's
    /// `framebuffer_srgb` where the target lets effects switch it).
    pub(super) encodes: bool,
}

impl Pipeline {
    /// Builds the pipeline: bind group 0 the uniform block, group 1 two bindings per texture
    /// unit, vertex buffers one per input, render state from the bundle.
    ///
    /// # Errors
    /// A vertex input has no semantic, wgpu rejects a shader or the pipeline, or the target
    /// cannot hold what the effect asks (blending into RGBA32F).
    pub fn new(gpu: &Gpu, effect: Arc<Effect>, via: Via, target: &Target) -> Result<Pipeline> {
        Pipeline::viewed(gpu, effect, via, target, false)
    }

    /// As [`Pipeline::new`], for a view that is `mirrored` (a cube-map face: GL's face
    /// orientations are left-handed), where each triangle's winding, and so which side is its
    /// front, is reversed.
    ///
    /// # Errors
    /// As [`Pipeline::new`].
    pub fn viewed(
        gpu: &Gpu,
        effect: Arc<Effect>,
        via: Via,
        target: &Target,
        mirrored: bool,
    ) -> Result<Pipeline> {
        target.check()?;
        let b = &effect.bundle;
        let encodes = target.encodes(b.render.framebuffer_srgb);
        let name = b.name.clone();
        if encodes != target.srgb && !gpu.switches_srgb_views() {
            return Err(Error::Invalid {
                message: format!(
                    "effect `{name}` switches the frame's sRGB encoding (`framebuffer_srgb`), and this adapter cannot view the frame both ways (no view formats)"
                ),
            });
        }
        let device = &gpu.device;

        let visibility = wgpu::ShaderStages::VERTEX_FRAGMENT;
        // (group, entry) for every slot the bundle lists.
        let mut entries: Vec<(u32, wgpu::BindGroupLayoutEntry)> = b
            .uniform_block
            .iter()
            .map(|u| {
                (
                    u.slot.group,
                    wgpu::BindGroupLayoutEntry {
                        binding: u.slot.binding,
                        visibility,
                        ty: wgpu::BindingType::Buffer {
                            ty: wgpu::BufferBindingType::Uniform,
                            has_dynamic_offset: false,
                            min_binding_size: wgpu::BufferSize::new(u64::from(u.size)),
                        },
                        count: None,
                    },
                )
            })
            .collect();
        for t in &b.textures {
            entries.push((
                t.texture.group,
                wgpu::BindGroupLayoutEntry {
                    binding: t.texture.binding,
                    visibility,
                    ty: wgpu::BindingType::Texture {
                        sample_type: if t.kind.is_depth() {
                            wgpu::TextureSampleType::Depth
                        } else {
                            wgpu::TextureSampleType::Float { filterable: true }
                        },
                        view_dimension: crate::texture::view_dimension(t.kind),
                        multisampled: false,
                    },
                    count: None,
                },
            ));
            entries.push((
                t.sampler.group,
                wgpu::BindGroupLayoutEntry {
                    binding: t.sampler.binding,
                    visibility,
                    ty: wgpu::BindingType::Sampler(if t.kind.is_depth() {
                        wgpu::SamplerBindingType::Comparison
                    } else {
                        wgpu::SamplerBindingType::Filtering
                    }),
                    count: None,
                },
            ));
        }
        let group_count = bind_group_count(b);

        let mut inputs = Vec::new();
        let mut attributes = Vec::new();
        for input in &b.vertex_inputs {
            let Some(semantic) = input_semantic(&input.name, input.semantic) else {
                return Err(Error::VertexInput {
                    effect: name,
                    input: input.name.clone(),
                    message: "has no semantic, so no mesh attribute can feed it (give it one under `attributes` in the effect file)".into(),
                });
            };
            use effectc_compiler::bundle::VertexFormat as F;
            let format = match input.format {
                F::Float32 => wgpu::VertexFormat::Float32,
                F::Float32x2 => wgpu::VertexFormat::Float32x2,
                F::Float32x3 => wgpu::VertexFormat::Float32x3,
                F::Float32x4 => wgpu::VertexFormat::Float32x4,
                other => {
                    return Err(Error::VertexInput {
                        effect: name,
                        input: input.name.clone(),
                        message: format!("is a {other}; meshes hold float attributes only"),
                    });
                }
            };
            inputs.push(semantic);
            attributes.push([wgpu::VertexAttribute {
                format,
                offset: 0,
                shader_location: input.location,
            }]);
        }
        // More inputs than WebGPU has vertex buffers: all of them from one interleaved buffer.
        let packed = attributes.len() > MAX_VERTEX_BUFFERS;
        let interleaved: Vec<wgpu::VertexAttribute> = (0u64..)
            .zip(&attributes)
            .map(|(i, [a])| wgpu::VertexAttribute {
                offset: i * ATTRIBUTE_STRIDE,
                ..*a
            })
            .collect();
        let buffers: Vec<Option<wgpu::VertexBufferLayout>> = if packed {
            vec![Some(wgpu::VertexBufferLayout {
                array_stride: ATTRIBUTE_STRIDE * interleaved.len() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &interleaved,
            })]
        } else {
            attributes
                .iter()
                .map(|a| {
                    Some(wgpu::VertexBufferLayout {
                        array_stride: ATTRIBUTE_STRIDE,
                        step_mode: wgpu::VertexStepMode::Vertex,
                        attributes: a,
                    })
                })
                .collect()
        };

        let blend = match b.render.blend {
            BlendMode::Opaque => None,
            BlendMode::Alpha => Some(wgpu::BlendState::ALPHA_BLENDING),
            BlendMode::Premultiplied => Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
            BlendMode::Additive => Some(wgpu::BlendState {
                color: wgpu::BlendComponent {
                    src_factor: wgpu::BlendFactor::One,
                    dst_factor: wgpu::BlendFactor::One,
                    operation: wgpu::BlendOperation::Add,
                },
                alpha: wgpu::BlendComponent::OVER,
            }),
        };
        if blend.is_some() && target.format == ColorFormat::Float32 {
            return Err(Error::Invalid {
                message: format!(
                    "effect `{name}` blends, and RGBA32F targets cannot be blended into (WebGPU)"
                ),
            });
        }
        let r = &b.render;
        // GL disables depth writes together with the depth test.
        let (depth_compare, depth_write) = if r.depth_test {
            (compare(r.depth_compare), r.depth_write)
        } else {
            (wgpu::CompareFunction::Always, false)
        };

        gpu.scoped(&name, "the pipeline", || {
            let modules: Vec<(Stage, wgpu::ShaderModule, String)> = effect
                .shaders
                .iter()
                .map(|s| {
                    let source = match via {
                        Via::Wgsl => wgpu::ShaderSource::Wgsl(s.wgsl.as_str().into()),
                        Via::Spirv => wgpu::ShaderSource::SpirV(s.spirv.as_slice().into()),
                    };
                    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
                        label: Some(&format!("{name} {:?}", s.stage)),
                        source,
                    });
                    (s.stage, module, s.entry_point.clone())
                })
                .collect();
            let layouts: Vec<wgpu::BindGroupLayout> = (0..group_count)
                .map(|g| {
                    let group: Vec<wgpu::BindGroupLayoutEntry> = entries
                        .iter()
                        .filter(|(eg, _)| *eg == g)
                        .map(|(_, e)| *e)
                        .collect();
                    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                        label: Some(&format!("{name} group {g}")),
                        entries: &group,
                    })
                })
                .collect();
            let layout_refs: Vec<Option<&wgpu::BindGroupLayout>> =
                layouts.iter().map(Some).collect();
            let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some(&name),
                bind_group_layouts: &layout_refs,
                immediate_size: 0,
            });
            let find = |stage| modules.iter().find(|(s, _, _)| *s == stage);
            let vertex = find(Stage::Vertex);
            let fragment = find(Stage::Fragment);
            let (Some((_, vs, vs_entry)), Some((_, fs, fs_entry))) = (vertex, fragment) else {
                return Err(Error::Invalid {
                    message: format!("effect `{name}` lacks a vertex or a fragment stage"),
                });
            };
            let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(&name),
                layout: Some(&layout),
                vertex: wgpu::VertexState {
                    module: vs,
                    entry_point: Some(vs_entry),
                    compilation_options: Default::default(),
                    buffers: &buffers,
                },
                primitive: wgpu::PrimitiveState {
                    topology: wgpu::PrimitiveTopology::TriangleList,
                    front_face: if mirrored {
                        wgpu::FrontFace::Cw
                    } else {
                        wgpu::FrontFace::Ccw
                    },
                    cull_mode: match r.cull {
                        CullMode::None => None,
                        CullMode::Front => Some(wgpu::Face::Front),
                        CullMode::Back => Some(wgpu::Face::Back),
                    },
                    ..Default::default()
                },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(depth_write),
                    depth_compare: Some(depth_compare),
                    stencil: Default::default(),
                    bias: Default::default(),
                }),
                multisample: wgpu::MultisampleState {
                    count: target.msaa,
                    ..Default::default()
                },
                fragment: Some(wgpu::FragmentState {
                    module: fs,
                    entry_point: Some(fs_entry),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: target.view_format(encodes),
                        blend,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            });
            Ok(Pipeline {
                effect: effect.clone(),
                pipeline,
                layouts,
                inputs,
                packed,
                encodes,
            })
        })?
    }
}

/// How many bind groups an effect's bundle uses: one past the highest group of its slots, and
/// at least the binding model's two.
pub(super) fn bind_group_count(b: &effectc_compiler::Bundle) -> u32 {
    let highest = b
        .uniform_block
        .iter()
        .map(|u| u.slot.group)
        .chain(
            b.textures
                .iter()
                .flat_map(|t| [t.texture.group, t.sampler.group]),
        )
        .max()
        .unwrap_or(0);
    (highest + 1).max(2)
}
