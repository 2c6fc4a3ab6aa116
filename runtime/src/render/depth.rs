//! Depth-only drawing for shadow maps: one pipeline of the runtime's own (positions in, depth
//! out, no fragment stage), so every object casts into a shadow map whatever its effect, even
//! one that samples that map.
//!
//! Consumes meshes and their model matrices; produces a depth texture's contents.

use std::sync::Arc;

use effectc_compiler::effect::AttributeSemantic;
use glam::Mat4;

use super::DepthDraw;
use super::draw::GpuMesh;
use crate::Gpu;
use crate::error::{Error, Result};

/// The depth format of shadow maps (sampled with a comparison sampler).
pub const SHADOW_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

const SHADER: &str = "
@group(0) @binding(0) var<uniform> model_to_clip: mat4x4<f32>;
@vertex fn vs(@location(0) position: vec4<f32>) -> @builtin(position) vec4<f32> {
    return model_to_clip * vec4<f32>(position.xyz, 1.0);
}
";

/// The depth-only pipeline.
pub struct DepthPipeline {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
}

impl DepthPipeline {
    /// # Errors
    /// wgpu rejected the shader or the pipeline.
    pub fn new(gpu: &Gpu) -> Result<DepthPipeline> {
        gpu.scoped("(shadow maps)", "the depth-only pipeline", || {
            let module = gpu
                .device
                .create_shader_module(wgpu::ShaderModuleDescriptor {
                    label: Some("effectc depth only"),
                    source: wgpu::ShaderSource::Wgsl(SHADER.into()),
                });
            let layout = gpu
                .device
                .create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                    label: Some("effectc depth only"),
                    entries: &[wgpu::BindGroupLayoutEntry {
                        binding: 0,
                        visibility: wgpu::ShaderStages::VERTEX,
                        ty: wgpu::BindingType::Buffer {
                            ty: wgpu::BufferBindingType::Uniform,
                            has_dynamic_offset: false,
                            min_binding_size: None,
                        },
                        count: None,
                    }],
                });
            let pipeline_layout =
                gpu.device
                    .create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                        label: Some("effectc depth only"),
                        bind_group_layouts: &[Some(&layout)],
                        immediate_size: 0,
                    });
            let pipeline = gpu
                .device
                .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                    label: Some("effectc depth only"),
                    layout: Some(&pipeline_layout),
                    vertex: wgpu::VertexState {
                        module: &module,
                        entry_point: Some("vs"),
                        compilation_options: Default::default(),
                        buffers: &[Some(wgpu::VertexBufferLayout {
                            array_stride: 16,
                            step_mode: wgpu::VertexStepMode::Vertex,
                            attributes: &[wgpu::VertexAttribute {
                                format: wgpu::VertexFormat::Float32x4,
                                offset: 0,
                                shader_location: 0,
                            }],
                        })],
                    },
                    // Both sides cast: a closed mesh's back faces keep its shadow where the
                    // receiving effect's bias would lose the front ones.
                    primitive: wgpu::PrimitiveState::default(),
                    depth_stencil: Some(wgpu::DepthStencilState {
                        format: SHADOW_FORMAT,
                        depth_write_enabled: Some(true),
                        depth_compare: Some(wgpu::CompareFunction::Less),
                        stencil: Default::default(),
                        bias: Default::default(),
                    }),
                    multisample: Default::default(),
                    fragment: None,
                    multiview_mask: None,
                    cache: None,
                });
            DepthPipeline { pipeline, layout }
        })
    }

    /// An object to draw into shadow maps.
    ///
    /// # Errors
    /// The mesh has no positions (it always has), or wgpu rejected the buffer.
    pub fn draw(&self, gpu: &Gpu, mesh: Arc<GpuMesh>, label: &str) -> Result<DepthDraw> {
        if !mesh.streams.contains_key(&AttributeSemantic::Position) {
            return Err(Error::Invalid {
                message: format!("`{label}` has no positions to cast a shadow with"),
            });
        }
        gpu.scoped(label, "a shadow caster", || {
            super::OwnDraw::new(gpu, &self.layout, 64, mesh, label)
        })
    }

    /// Draws the objects' depth into `depth` (cleared to 1) as `world_to_clip` sees them.
    ///
    /// # Errors
    /// wgpu reported an error, or the device was lost.
    pub fn render(
        &self,
        gpu: &Gpu,
        depth: &wgpu::TextureView,
        draws: &[DepthDraw],
        world_to_clip: Mat4,
    ) -> Result<()> {
        for d in draws {
            let m = world_to_clip * d.model_to_world;
            gpu.queue
                .write_buffer(&d.buffer, 0, bytemuck::cast_slice(&m.to_cols_array()));
        }
        gpu.scoped("(shadow map)", "a shadow map", || {
            let mut encoder = gpu
                .device
                .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                    label: Some("effectc shadow map"),
                });
            {
                let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("effectc shadow map"),
                    color_attachments: &[],
                    depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                        view: depth,
                        depth_ops: Some(wgpu::Operations {
                            load: wgpu::LoadOp::Clear(1.0),
                            store: wgpu::StoreOp::Store,
                        }),
                        stencil_ops: None,
                    }),
                    timestamp_writes: None,
                    occlusion_query_set: None,
                    multiview_mask: None,
                });
                pass.set_pipeline(&self.pipeline);
                for d in draws {
                    let Some(positions) = d.mesh.streams.get(&AttributeSemantic::Position) else {
                        continue;
                    };
                    pass.set_bind_group(0, &d.group, &[]);
                    pass.set_vertex_buffer(0, positions.slice(..));
                    pass.set_index_buffer(d.mesh.index.slice(..), wgpu::IndexFormat::Uint32);
                    pass.draw_indexed(0..d.mesh.index_count, 0, 0..1);
                }
            }
            gpu.queue.submit([encoder.finish()]);
        })
    }
}
