//! Light maps baked on the GPU: an object's mesh drawn in its light-map layout
//! ([`crate::mesh::Mesh::texcoords1`]), each texel lit as the surface point it stands for (the
//! ambient term and the diffuse term of each scene light, in linear light), then dilated so
//! that filtering at a face's edge reads the face's own light instead of the empty gutter.
//!
//! Consumes an object's mesh, its model matrix and the scene's lights; produces the light map's
//! base level (the caller makes its mip chain). One pipeline pair of the runtime's own, shared by
//! every light map of a scene.

use std::sync::Arc;

use effectc_compiler::effect::AttributeSemantic;
use glam::{Mat4, Vec3, Vec4};

use super::BakeDraw;
use super::draw::GpuMesh;
use crate::Gpu;
use crate::error::{Error, Result};

/// Format of the baked texels before dilation: linear, and with the coverage in alpha.
const BAKED: wgpu::TextureFormat = wgpu::TextureFormat::Rgba16Float;

const SHADER: &str = "
struct Bake {
    model_to_world: mat4x4<f32>,
    normal_to_world: mat4x4<f32>,
    light_position: array<vec4<f32>, 2>,
    light_color: array<vec4<f32>, 2>,
    ambient: vec4<f32>,
}
@group(0) @binding(0) var<uniform> bake: Bake;
struct Surface {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
}
// A texel's row runs as an image's: light-map v = 0 is the texture's first row.
@vertex fn bake_vs(@location(0) position: vec4<f32>, @location(1) normal: vec4<f32>,
                   @location(2) spot: vec4<f32>) -> Surface {
    let world = bake.model_to_world * vec4<f32>(position.xyz, 1.0);
    let n = (bake.normal_to_world * vec4<f32>(normal.xyz, 0.0)).xyz;
    return Surface(vec4<f32>(spot.x * 2.0 - 1.0, 1.0 - spot.y * 2.0, 0.5, 1.0), world.xyz, n);
}
@fragment fn bake_fs(s: Surface) -> @location(0) vec4<f32> {
    let n = normalize(s.normal);
    var e = bake.ambient.rgb;
    for (var i = 0; i < 2; i++) {
        let l = normalize(bake.light_position[i].xyz - s.world);
        e += max(dot(n, l), 0.0) * bake.light_color[i].rgb;
    }
    return vec4<f32>(e, 1.0);
}

@group(0) @binding(0) var baked: texture_2d<f32>;
@vertex fn fill_vs(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let uv = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    return vec4<f32>(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, 0.0, 1.0);
}
// An empty texel takes the mean of the covered ones within two texels: the gutter a face's
// bilinear filtering (and the first levels of its mip chain) reach.
@fragment fn fill_fs(@builtin(position) at: vec4<f32>) -> @location(0) vec4<f32> {
    let size = vec2<i32>(textureDimensions(baked));
    let p = vec2<i32>(at.xy);
    let own = textureLoad(baked, p, 0);
    if (own.a > 0.0) {
        return vec4<f32>(own.rgb, 1.0);
    }
    var sum = vec4<f32>(0.0);
    for (var dy = -2; dy <= 2; dy++) {
        for (var dx = -2; dx <= 2; dx++) {
            let q = clamp(p + vec2<i32>(dx, dy), vec2<i32>(0), size - 1);
            let t = textureLoad(baked, q, 0);
            sum += vec4<f32>(t.rgb * t.a, t.a);
        }
    }
    if (sum.a > 0.0) {
        return vec4<f32>(sum.rgb / sum.a, 1.0);
    }
    return vec4<f32>(0.0, 0.0, 0.0, 1.0);
}
";

/// Bytes of the `Bake` uniform struct.
const UNIFORM_BYTES: u64 = 208;

/// The bake and dilation pipelines.
pub struct LightBaker {
    bake: wgpu::RenderPipeline,
    bake_layout: wgpu::BindGroupLayout,
    fill: wgpu::RenderPipeline,
    fill_layout: wgpu::BindGroupLayout,
}

/// The light a bake adds up: ambient, and each light's (world position, colour).
pub struct Lighting {
    pub ambient: Vec3,
    pub lights: [(Vec3, Vec3); 2],
}

impl LightBaker {
    /// # Errors
    /// wgpu rejected the shader or a pipeline.
    pub fn new(gpu: &Gpu) -> Result<LightBaker> {
        gpu.scoped("(light maps)", "the light-map pipelines", || {
            let module = gpu
                .device
                .create_shader_module(wgpu::ShaderModuleDescriptor {
                    label: Some("effectc light map"),
                    source: wgpu::ShaderSource::Wgsl(SHADER.into()),
                });
            let entry = |ty: wgpu::BindingType, visibility: wgpu::ShaderStages| {
                gpu.device
                    .create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                        label: Some("effectc light map"),
                        entries: &[wgpu::BindGroupLayoutEntry {
                            binding: 0,
                            visibility,
                            ty,
                            count: None,
                        }],
                    })
            };
            let bake_layout = entry(
                wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                wgpu::ShaderStages::VERTEX_FRAGMENT,
            );
            let fill_layout = entry(
                wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: false },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
                wgpu::ShaderStages::FRAGMENT,
            );
            let pipeline = |layout: &wgpu::BindGroupLayout,
                            (vs, fs): (&str, &str),
                            buffers: &[Option<wgpu::VertexBufferLayout>],
                            format: wgpu::TextureFormat| {
                let pipeline_layout =
                    gpu.device
                        .create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                            label: Some("effectc light map"),
                            bind_group_layouts: &[Some(layout)],
                            immediate_size: 0,
                        });
                gpu.device
                    .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                        label: Some("effectc light map"),
                        layout: Some(&pipeline_layout),
                        vertex: wgpu::VertexState {
                            module: &module,
                            entry_point: Some(vs),
                            compilation_options: Default::default(),
                            buffers,
                        },
                        // A layout's faces may run either way round: all are drawn.
                        primitive: wgpu::PrimitiveState::default(),
                        depth_stencil: None,
                        multisample: Default::default(),
                        fragment: Some(wgpu::FragmentState {
                            module: &module,
                            entry_point: Some(fs),
                            compilation_options: Default::default(),
                            targets: &[Some(format.into())],
                        }),
                        multiview_mask: None,
                        cache: None,
                    })
            };
            // Position, normal and light-map coordinates, one stream each.
            let attributes = [0, 1, 2].map(|location| {
                [wgpu::VertexAttribute {
                    format: wgpu::VertexFormat::Float32x4,
                    offset: 0,
                    shader_location: location,
                }]
            });
            let buffers: Vec<Option<wgpu::VertexBufferLayout>> = attributes
                .iter()
                .map(|a| {
                    Some(wgpu::VertexBufferLayout {
                        array_stride: 16,
                        step_mode: wgpu::VertexStepMode::Vertex,
                        attributes: a,
                    })
                })
                .collect();
            LightBaker {
                bake: pipeline(&bake_layout, ("bake_vs", "bake_fs"), &buffers, BAKED),
                fill: pipeline(
                    &fill_layout,
                    ("fill_vs", "fill_fs"),
                    &[],
                    wgpu::TextureFormat::Rgba8Unorm,
                ),
                bake_layout,
                fill_layout,
            }
        })
    }

    /// An object to bake a light map of.
    ///
    /// # Errors
    /// The mesh has no normals (built-in shapes and OBJ files always get them), or wgpu
    /// rejected the buffer.
    pub fn draw(&self, gpu: &Gpu, mesh: Arc<GpuMesh>, label: &str) -> Result<BakeDraw> {
        if !mesh.streams.contains_key(&AttributeSemantic::Normal) {
            return Err(Error::Invalid {
                message: format!("`{label}` has no normals to light a light map with"),
            });
        }
        gpu.scoped(label, "a light-mapped object", || {
            super::OwnDraw::new(gpu, &self.bake_layout, UNIFORM_BYTES, mesh, label)
        })
    }

    /// Bakes `draw`'s light map into `target` (an RGBA8 2D view of `size`²).
    ///
    /// # Errors
    /// wgpu reported an error, or the device was lost.
    pub fn render(
        &self,
        gpu: &Gpu,
        target: &wgpu::TextureView,
        size: u32,
        draw: &BakeDraw,
        lighting: &Lighting,
    ) -> Result<()> {
        let normal_to_world = Mat4::from_mat3(
            glam::Mat3::from_mat4(draw.model_to_world)
                .inverse()
                .transpose(),
        );
        let mut values: Vec<f32> = Vec::with_capacity(UNIFORM_BYTES as usize / 4);
        values.extend(draw.model_to_world.to_cols_array());
        values.extend(normal_to_world.to_cols_array());
        for (p, _) in &lighting.lights {
            values.extend(p.extend(1.0).to_array());
        }
        for (_, c) in &lighting.lights {
            values.extend(c.extend(1.0).to_array());
        }
        values.extend(Vec4::from((lighting.ambient, 1.0)).to_array());
        gpu.queue
            .write_buffer(&draw.buffer, 0, bytemuck::cast_slice(&values));
        let Some(streams) = [
            AttributeSemantic::Position,
            AttributeSemantic::Normal,
            AttributeSemantic::TexCoord1,
        ]
        .iter()
        .map(|s| draw.mesh.streams.get(s))
        .collect::<Option<Vec<_>>>() else {
            return Err(Error::Invalid {
                message: "a light-mapped object needs positions, normals and texture coordinates"
                    .into(),
            });
        };
        gpu.scoped("(light map)", "a light map", || {
            let baked = gpu.device.create_texture(&wgpu::TextureDescriptor {
                label: Some("effectc light map (baked)"),
                size: wgpu::Extent3d {
                    width: size,
                    height: size,
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: BAKED,
                usage: wgpu::TextureUsages::TEXTURE_BINDING
                    | wgpu::TextureUsages::RENDER_ATTACHMENT,
                view_formats: &[],
            });
            let baked_view = baked.create_view(&Default::default());
            let fill_group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("effectc light map"),
                layout: &self.fill_layout,
                entries: &[wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&baked_view),
                }],
            });
            let mut encoder = gpu
                .device
                .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                    label: Some("effectc light map"),
                });
            let attachment = |view| {
                Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                        store: wgpu::StoreOp::Store,
                    },
                })
            };
            {
                let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("effectc light map (bake)"),
                    color_attachments: &[attachment(&baked_view)],
                    depth_stencil_attachment: None,
                    timestamp_writes: None,
                    occlusion_query_set: None,
                    multiview_mask: None,
                });
                pass.set_pipeline(&self.bake);
                pass.set_bind_group(0, &draw.group, &[]);
                for (slot, s) in streams.iter().enumerate() {
                    pass.set_vertex_buffer(slot as u32, s.slice(..));
                }
                pass.set_index_buffer(draw.mesh.index.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..draw.mesh.index_count, 0, 0..1);
            }
            {
                let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("effectc light map (fill)"),
                    color_attachments: &[attachment(target)],
                    depth_stencil_attachment: None,
                    timestamp_writes: None,
                    occlusion_query_set: None,
                    multiview_mask: None,
                });
                pass.set_pipeline(&self.fill);
                pass.set_bind_group(0, &fill_group, &[]);
                pass.draw(0..3, 0..1);
            }
            gpu.queue.submit([encoder.finish()]);
        })
    }
}
