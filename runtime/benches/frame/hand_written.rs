//! The texture scene written against wgpu directly, as a careful hand-written program would:
//! one interleaved vertex buffer, attachments and their views made once, one uniform buffer and
//! bind group per object, the texture's bind group shared. [`Extras`] adds, one by one, the work
//! the runtime does beyond that, so that the two programs can be made to do the same work and
//! each extra priced.

use std::path::Path;

use effectc_runtime::mesh::MeshSource;
use effectc_runtime::texture::{Procedural, Texture};
use effectc_runtime::{Effect, Gpu};
use glam::Mat4;
use wgpu::util::DeviceExt as _;

/// Work beyond drawing the frame and reading it back.
#[derive(Clone, Copy, Debug, Default)]
pub struct Extras {
    /// Validation and out-of-memory error scopes around the frame's encoding and submission.
    pub error_scopes: bool,
    /// Timestamps around the render pass, resolved and read back with the frame.
    pub timestamps: bool,
    /// The attachments' views made anew each frame instead of once.
    pub views_per_frame: bool,
}

pub struct HandWritten {
    pipeline: wgpu::RenderPipeline,
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    index_count: u32,
    /// Per object: its uniform buffer, bind group 0 and model matrix.
    objects: Vec<(wgpu::Buffer, wgpu::BindGroup, Mat4)>,
    texture_group: wgpu::BindGroup,
    /// The uniform block's size and its three matrices' offsets (model, view, projection).
    uniform_size: usize,
    offsets: [usize; 3],
    view: Mat4,
    projection: Mat4,
    clear: wgpu::Color,
    size: (u32, u32),
    color: wgpu::Texture,
    depth: wgpu::Texture,
    views: (wgpu::TextureView, wgpu::TextureView),
    readback: wgpu::Buffer,
    timestamps: Option<(wgpu::QuerySet, wgpu::Buffer, wgpu::Buffer)>,
    extras: Extras,
}

/// What the runtime's scene decided, for the hand-written program to draw the same frame.
pub struct Setup<'a> {
    pub effect: &'a Path,
    pub size: (u32, u32),
    pub clear: [f64; 4],
    pub view: Mat4,
    pub projection: Mat4,
    /// Each object's model-to-world matrix; every object is the same cube.
    pub models: Vec<Mat4>,
}

impl HandWritten {
    pub fn new(gpu: &Gpu, setup: &Setup<'_>, extras: Extras) -> HandWritten {
        let device = &gpu.device;
        let effect = Effect::compile(setup.effect, &[]).unwrap();
        let block = effect.bundle.uniform_block.as_ref().unwrap();
        let offset = |name: &str| {
            block
                .members
                .iter()
                .find(|m| m.name == name)
                .map(|m| m.offset as usize)
                .unwrap()
        };
        let offsets = [
            offset("modelToWorld"),
            offset("worldToView"),
            offset("viewToClip"),
        ];
        let module = |i: usize| {
            device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: None,
                source: wgpu::ShaderSource::Wgsl(effect.shaders[i].wgsl.as_str().into()),
            })
        };
        let (vs, fs) = (module(0), module(1));
        let mesh = MeshSource::Cube { size: 1.6 }
            .build(Path::new("."))
            .unwrap();
        let uvs = mesh.texcoords.as_ref().unwrap();
        let mut interleaved: Vec<f32> = Vec::new();
        for (p, t) in mesh.positions.iter().zip(uvs) {
            interleaved.extend([p.x, p.y, p.z, t.x, t.y]);
        }
        let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: None,
            contents: bytemuck::cast_slice(&interleaved),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let indices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: None,
            contents: bytemuck::cast_slice(&mesh.indices),
            usage: wgpu::BufferUsages::INDEX,
        });
        let texels = Procedural::UvTest {
            size: 256,
            cells: 8,
        }
        .generate()
        .unwrap()
        .with_mipmaps();
        let texture = Texture::upload(gpu, &texels, "uv").unwrap();
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            address_mode_u: wgpu::AddressMode::Repeat,
            address_mode_v: wgpu::AddressMode::Repeat,
            address_mode_w: wgpu::AddressMode::Repeat,
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            mipmap_filter: wgpu::MipmapFilterMode::Linear,
            lod_max_clamp: 32.0,
            ..Default::default()
        });
        let all = wgpu::ShaderStages::VERTEX_FRAGMENT;
        let entry = |binding, ty| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: all,
            ty,
            count: None,
        };
        let layout0 = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: None,
            entries: &[entry(
                0,
                wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
            )],
        });
        let layout1 = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: None,
            entries: &[
                entry(
                    0,
                    wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                ),
                entry(
                    1,
                    wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                ),
            ],
        });
        let objects = setup
            .models
            .iter()
            .map(|&model| {
                let buffer = device.create_buffer(&wgpu::BufferDescriptor {
                    label: None,
                    size: u64::from(block.size),
                    usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                    mapped_at_creation: false,
                });
                let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: None,
                    layout: &layout0,
                    entries: &[wgpu::BindGroupEntry {
                        binding: 0,
                        resource: buffer.as_entire_binding(),
                    }],
                });
                (buffer, group, model)
            })
            .collect();
        let texture_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &layout1,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&texture.view),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Sampler(&sampler),
                },
            ],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: None,
            bind_group_layouts: &[Some(&layout0), Some(&layout1)],
            immediate_size: 0,
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: None,
            layout: Some(&layout),
            vertex: wgpu::VertexState {
                module: &vs,
                entry_point: Some("main"),
                compilation_options: Default::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: 20,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x2],
                })],
            },
            primitive: wgpu::PrimitiveState {
                cull_mode: Some(wgpu::Face::Back),
                ..Default::default()
            },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: wgpu::TextureFormat::Depth32Float,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample: Default::default(),
            fragment: Some(wgpu::FragmentState {
                module: &fs,
                entry_point: Some("main"),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::TextureFormat::Rgba8UnormSrgb.into())],
            }),
            multiview_mask: None,
            cache: None,
        });
        let (width, height) = setup.size;
        let target = |format, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: None,
                size: wgpu::Extent3d {
                    width,
                    height,
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let color = target(
            wgpu::TextureFormat::Rgba8UnormSrgb,
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        );
        let depth = target(
            wgpu::TextureFormat::Depth32Float,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        );
        let views = (
            color.create_view(&Default::default()),
            depth.create_view(&Default::default()),
        );
        assert_eq!(width * 4 % wgpu::COPY_BYTES_PER_ROW_ALIGNMENT, 0);
        let buffer = |size, usage| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: None,
                size,
                usage,
                mapped_at_creation: false,
            })
        };
        let read = wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST;
        let timestamps = extras.timestamps.then(|| {
            assert!(
                device.features().contains(wgpu::Features::TIMESTAMP_QUERY),
                "timestamps asked of an adapter without them"
            );
            (
                device.create_query_set(&wgpu::QuerySetDescriptor {
                    label: None,
                    ty: wgpu::QueryType::Timestamp,
                    count: 2,
                }),
                buffer(
                    16,
                    wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
                ),
                buffer(16, read),
            )
        });
        let [r, g, b, a] = setup.clear;
        HandWritten {
            pipeline,
            vertices,
            indices,
            index_count: mesh.indices.len() as u32,
            objects,
            texture_group,
            uniform_size: block.size as usize,
            offsets,
            view: setup.view,
            projection: setup.projection,
            clear: wgpu::Color { r, g, b, a },
            size: setup.size,
            color,
            depth,
            views,
            readback: buffer(u64::from(width * 4 * height), read),
            timestamps,
            extras,
        }
    }

    /// Draws the frame and reads it back: RGBA8 sRGB rows.
    pub fn frame(&self, gpu: &Gpu) -> Vec<u8> {
        let mut bytes = vec![0u8; self.uniform_size];
        for (buffer, _, model) in &self.objects {
            for (m, at) in [model, &self.view, &self.projection]
                .into_iter()
                .zip(self.offsets)
            {
                bytes[at..at + 64].copy_from_slice(bytemuck::bytes_of(&m.to_cols_array()));
            }
            gpu.queue.write_buffer(buffer, 0, &bytes);
        }
        let scopes = self.extras.error_scopes.then(|| {
            (
                gpu.device.push_error_scope(wgpu::ErrorFilter::OutOfMemory),
                gpu.device.push_error_scope(wgpu::ErrorFilter::Validation),
            )
        });
        let fresh;
        let (color, depth) = if self.extras.views_per_frame {
            fresh = (
                self.color.create_view(&Default::default()),
                self.depth.create_view(&Default::default()),
            );
            (&fresh.0, &fresh.1)
        } else {
            (&self.views.0, &self.views.1)
        };
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: None,
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: color,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(self.clear),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: depth,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: self.timestamps.as_ref().map(|(queries, ..)| {
                    wgpu::RenderPassTimestampWrites {
                        query_set: queries,
                        beginning_of_pass_write_index: Some(0),
                        end_of_pass_write_index: Some(1),
                    }
                }),
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(1, &self.texture_group, &[]);
            pass.set_vertex_buffer(0, self.vertices.slice(..));
            pass.set_index_buffer(self.indices.slice(..), wgpu::IndexFormat::Uint32);
            for (_, group, _) in &self.objects {
                pass.set_bind_group(0, group, &[]);
                pass.draw_indexed(0..self.index_count, 0, 0..1);
            }
        }
        let (width, height) = self.size;
        encoder.copy_texture_to_buffer(
            self.color.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &self.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(width * 4),
                    rows_per_image: Some(height),
                },
            },
            wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
        );
        if let Some((queries, resolve, readback)) = &self.timestamps {
            encoder.resolve_query_set(queries, 0..2, resolve, 0);
            encoder.copy_buffer_to_buffer(resolve, 0, readback, 0, 16);
        }
        gpu.queue.submit([encoder.finish()]);
        if let Some((oom, validation)) = scopes {
            assert!(pollster::block_on(validation.pop()).is_none());
            assert!(pollster::block_on(oom.pop()).is_none());
        }
        let slice = self.readback.slice(..);
        slice.map_async(wgpu::MapMode::Read, |_| {});
        if let Some((.., readback)) = &self.timestamps {
            readback.slice(..).map_async(wgpu::MapMode::Read, |_| {});
        }
        gpu.device
            .poll(wgpu::PollType::wait_indefinitely())
            .unwrap();
        if let Some((.., readback)) = &self.timestamps {
            let view = readback.slice(..).get_mapped_range().unwrap();
            std::hint::black_box(u64::from_le_bytes(view[8..16].try_into().unwrap()));
            drop(view);
            readback.unmap();
        }
        let pixels = slice.get_mapped_range().unwrap().to_vec();
        self.readback.unmap();
        pixels
    }
}
