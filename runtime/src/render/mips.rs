//! Mip chains for rendered textures, made on the GPU after each pass: each level a bilinear
//! reduction of the one above (the mean of each 2 × 2 block of stored values: rendered
//! textures are `GL_RGBA8`, as a GL program's render targets), as `glGenerateMipmap` does. A dynamic map
//! sampled far away then filters as a static one with its CPU-made chain does.
//!
//! Consumes an `Rgba8Unorm` texture whose level 0 is drawn; produces its other levels.

use crate::Gpu;
use crate::error::Result;

const SHADER: &str = "
@group(0) @binding(0) var above: texture_2d<f32>;
@group(0) @binding(1) var smp: sampler;
struct Out { @builtin(position) position: vec4<f32>, @location(0) uv: vec2<f32> }
@vertex fn vs(@builtin(vertex_index) i: u32) -> Out {
    // One triangle over the level; uv (0, 0) at its first row, as the texels are stored.
    let uv = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    return Out(vec4<f32>(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, 0.0, 1.0), uv);
}
@fragment fn fs(v: Out) -> @location(0) vec4<f32> {
    return textureSampleLevel(above, smp, v.uv, 0.0);
}
";

/// The number of levels a full chain of a `width` × `height` texture has.
pub fn levels(width: u32, height: u32) -> u32 {
    32 - width.max(height).max(1).leading_zeros()
}

/// The pipeline that makes one level from the level above.
pub struct MipGenerator {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
}

impl MipGenerator {
    /// # Errors
    /// wgpu rejected the shader or the pipeline.
    pub fn new(gpu: &Gpu) -> Result<MipGenerator> {
        gpu.scoped("(mip chains)", "the mip-chain pipeline", || {
            let module = gpu
                .device
                .create_shader_module(wgpu::ShaderModuleDescriptor {
                    label: Some("effectc mip chain"),
                    source: wgpu::ShaderSource::Wgsl(SHADER.into()),
                });
            let layout = gpu
                .device
                .create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                    label: Some("effectc mip chain"),
                    entries: &[
                        wgpu::BindGroupLayoutEntry {
                            binding: 0,
                            visibility: wgpu::ShaderStages::FRAGMENT,
                            ty: wgpu::BindingType::Texture {
                                sample_type: wgpu::TextureSampleType::Float { filterable: true },
                                view_dimension: wgpu::TextureViewDimension::D2,
                                multisampled: false,
                            },
                            count: None,
                        },
                        wgpu::BindGroupLayoutEntry {
                            binding: 1,
                            visibility: wgpu::ShaderStages::FRAGMENT,
                            ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                            count: None,
                        },
                    ],
                });
            let pipeline_layout =
                gpu.device
                    .create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                        label: Some("effectc mip chain"),
                        bind_group_layouts: &[Some(&layout)],
                        immediate_size: 0,
                    });
            let pipeline = gpu
                .device
                .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                    label: Some("effectc mip chain"),
                    layout: Some(&pipeline_layout),
                    vertex: wgpu::VertexState {
                        module: &module,
                        entry_point: Some("vs"),
                        compilation_options: Default::default(),
                        buffers: &[],
                    },
                    primitive: wgpu::PrimitiveState::default(),
                    depth_stencil: None,
                    multisample: Default::default(),
                    fragment: Some(wgpu::FragmentState {
                        module: &module,
                        entry_point: Some("fs"),
                        compilation_options: Default::default(),
                        targets: &[Some(wgpu::TextureFormat::Rgba8Unorm.into())],
                    }),
                    multiview_mask: None,
                    cache: None,
                });
            let sampler = gpu.device.create_sampler(&wgpu::SamplerDescriptor {
                label: Some("effectc mip chain"),
                mag_filter: wgpu::FilterMode::Linear,
                min_filter: wgpu::FilterMode::Linear,
                ..Default::default()
            });
            MipGenerator {
                pipeline,
                layout,
                sampler,
            }
        })
    }

    /// Makes levels 1.. of every layer of `texture` from its level 0.
    ///
    /// # Errors
    /// wgpu reported an error, or the device was lost.
    pub fn generate(&self, gpu: &Gpu, texture: &wgpu::Texture) -> Result<()> {
        let view = |layer: u32, level: u32| {
            texture.create_view(&wgpu::TextureViewDescriptor {
                dimension: Some(wgpu::TextureViewDimension::D2),
                base_array_layer: layer,
                array_layer_count: Some(1),
                base_mip_level: level,
                mip_level_count: Some(1),
                ..Default::default()
            })
        };
        gpu.scoped("(mip chain)", "a rendered texture's mip chain", || {
            let mut encoder = gpu
                .device
                .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                    label: Some("effectc mip chain"),
                });
            for layer in 0..texture.depth_or_array_layers() {
                for level in 1..texture.mip_level_count() {
                    let above = view(layer, level - 1);
                    let group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
                        label: Some("effectc mip chain"),
                        layout: &self.layout,
                        entries: &[
                            wgpu::BindGroupEntry {
                                binding: 0,
                                resource: wgpu::BindingResource::TextureView(&above),
                            },
                            wgpu::BindGroupEntry {
                                binding: 1,
                                resource: wgpu::BindingResource::Sampler(&self.sampler),
                            },
                        ],
                    });
                    let target = view(layer, level);
                    let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                        label: Some("effectc mip chain"),
                        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                            view: &target,
                            depth_slice: None,
                            resolve_target: None,
                            ops: wgpu::Operations {
                                load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                                store: wgpu::StoreOp::Store,
                            },
                        })],
                        depth_stencil_attachment: None,
                        timestamp_writes: None,
                        occlusion_query_set: None,
                        multiview_mask: None,
                    });
                    pass.set_pipeline(&self.pipeline);
                    pass.set_bind_group(0, &group, &[]);
                    pass.draw(0..3, 0..1);
                }
            }
            gpu.queue.submit([encoder.finish()]);
        })
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_full_chain_ends_at_one_texel() {
        assert_eq!(super::levels(1, 1), 1);
        assert_eq!(super::levels(128, 128), 8);
        assert_eq!(super::levels(320, 240), 9);
    }
}
