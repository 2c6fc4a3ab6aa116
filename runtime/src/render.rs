//! Pipelines and draws: turns an [`Effect`] into a wgpu render pipeline whose bind group
//! layouts come from the bundle's tables, binds texture units and uniforms to it, and renders
//! draws into an offscreen target that is read back as a [`Frame`].
//!
//! Consumes effects, meshes, [`Units`] and [`Uniforms`]; produces frames.

use std::collections::HashMap;
use std::sync::{Arc, Mutex};

use effectc_compiler::Stage;
use effectc_compiler::bundle::TextureBinding;
use effectc_compiler::effect::{
    AttributeSemantic, BlendMode, CompareFunction, CullMode, MagFilter, MinFilter, SamplerState,
    WrapMode,
};
use glam::Vec4;

use crate::Gpu;
use crate::effect::Effect;
use crate::error::{Error, Result};
use crate::frame::{Frame, Pixels};
use crate::mesh::Mesh;
use crate::uniforms::Uniforms;
use crate::units::Units;

/// Which compiled form of the shaders wgpu is given.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Via {
    #[default]
    Wgsl,
    Spirv,
}

impl std::str::FromStr for Via {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "wgsl" => Ok(Via::Wgsl),
            "spirv" => Ok(Via::Spirv),
            _ => Err(format!("unknown shader form `{s}` (wgsl or spirv)")),
        }
    }
}

/// The colour format of a frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ColorFormat {
    /// 8-bit sRGB, what a PNG holds.
    #[default]
    Srgb8,
    /// 32-bit float linear, for exact numeric checks (no blending, no MSAA).
    Float32,
}

impl ColorFormat {
    fn wgpu(self) -> wgpu::TextureFormat {
        match self {
            ColorFormat::Srgb8 => wgpu::TextureFormat::Rgba8UnormSrgb,
            ColorFormat::Float32 => wgpu::TextureFormat::Rgba32Float,
        }
    }
}

/// Size and format of an offscreen frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Target {
    pub width: u32,
    pub height: u32,
    pub format: ColorFormat,
    /// 1 or 4 samples per pixel.
    pub msaa: u32,
}

impl Target {
    pub fn new(width: u32, height: u32) -> Target {
        Target {
            width,
            height,
            format: ColorFormat::Srgb8,
            msaa: 1,
        }
    }

    fn check(&self) -> Result<()> {
        let invalid = |message: String| Err(Error::Invalid { message });
        if self.width == 0 || self.height == 0 || self.width > 8192 || self.height > 8192 {
            return invalid(format!(
                "a frame of {}×{} is outside 1..=8192 in each dimension",
                self.width, self.height
            ));
        }
        if self.msaa != 1 && self.msaa != 4 {
            return invalid(format!("MSAA takes 1 or 4 samples, not {}", self.msaa));
        }
        if self.msaa != 1 && self.format == ColorFormat::Float32 {
            return invalid("RGBA32F frames cannot be multisampled (WebGPU)".into());
        }
        Ok(())
    }
}

/// Vertex attributes are uploaded as four floats each, one buffer per attribute; a pipeline
/// reads as many components as the shader declares.
const ATTRIBUTE_STRIDE: u64 = 16;

/// The vertex semantic a bundle input is fed from: its declared semantic, else its name if it
/// is one of the standard names.
fn input_semantic(name: &str, declared: Option<AttributeSemantic>) -> Option<AttributeSemantic> {
    declared.or(match name {
        "position" => Some(AttributeSemantic::Position),
        "normal" => Some(AttributeSemantic::Normal),
        "texcoord" => Some(AttributeSemantic::TexCoord),
        "tangent" => Some(AttributeSemantic::Tangent),
        "color" => Some(AttributeSemantic::Color),
        _ => None,
    })
}

/// A render pipeline for one effect and one target format.
pub struct Pipeline {
    pub effect: Arc<Effect>,
    pipeline: wgpu::RenderPipeline,
    uniform_layout: wgpu::BindGroupLayout,
    texture_layout: wgpu::BindGroupLayout,
    /// Semantic of each vertex buffer slot, in slot order.
    inputs: Vec<AttributeSemantic>,
}

impl Pipeline {
    /// Builds the pipeline: bind group 0 the uniform block, group 1 two bindings per texture
    /// unit, vertex buffers one per input, render state from the bundle.
    ///
    /// # Errors
    /// A vertex input has no semantic, wgpu rejects a shader or the pipeline, or the target
    /// cannot hold what the effect asks (blending into RGBA32F).
    pub fn new(gpu: &Gpu, effect: Arc<Effect>, via: Via, target: &Target) -> Result<Pipeline> {
        target.check()?;
        let b = &effect.bundle;
        let name = b.name.clone();
        let device = &gpu.device;

        let visibility = wgpu::ShaderStages::VERTEX_FRAGMENT;
        let uniform_entries: Vec<wgpu::BindGroupLayoutEntry> = b
            .uniform_block
            .iter()
            .map(|u| wgpu::BindGroupLayoutEntry {
                binding: u.slot.binding,
                visibility,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: wgpu::BufferSize::new(u64::from(u.size)),
                },
                count: None,
            })
            .collect();
        let mut texture_entries = Vec::new();
        for t in &b.textures {
            texture_entries.push(wgpu::BindGroupLayoutEntry {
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
            });
            texture_entries.push(wgpu::BindGroupLayoutEntry {
                binding: t.sampler.binding,
                visibility,
                ty: wgpu::BindingType::Sampler(if t.kind.is_depth() {
                    wgpu::SamplerBindingType::Comparison
                } else {
                    wgpu::SamplerBindingType::Filtering
                }),
                count: None,
            });
        }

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
            let format = match input.format.as_str() {
                "Float32" => wgpu::VertexFormat::Float32,
                "Float32x2" => wgpu::VertexFormat::Float32x2,
                "Float32x3" => wgpu::VertexFormat::Float32x3,
                "Float32x4" => wgpu::VertexFormat::Float32x4,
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
        let buffers: Vec<Option<wgpu::VertexBufferLayout>> = attributes
            .iter()
            .map(|a| {
                Some(wgpu::VertexBufferLayout {
                    array_stride: ATTRIBUTE_STRIDE,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: a,
                })
            })
            .collect();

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
            let uniform_layout =
                device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                    label: Some(&format!("{name} uniforms")),
                    entries: &uniform_entries,
                });
            let texture_layout =
                device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                    label: Some(&format!("{name} texture units")),
                    entries: &texture_entries,
                });
            let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some(&name),
                bind_group_layouts: &[Some(&uniform_layout), Some(&texture_layout)],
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
                    front_face: wgpu::FrontFace::Ccw,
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
                        format: target.format.wgpu(),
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
                uniform_layout,
                texture_layout,
                inputs,
            })
        })?
    }
}

const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

fn compare(c: CompareFunction) -> wgpu::CompareFunction {
    match c {
        CompareFunction::Never => wgpu::CompareFunction::Never,
        CompareFunction::Less => wgpu::CompareFunction::Less,
        CompareFunction::Equal => wgpu::CompareFunction::Equal,
        CompareFunction::LessEqual => wgpu::CompareFunction::LessEqual,
        CompareFunction::Greater => wgpu::CompareFunction::Greater,
        CompareFunction::NotEqual => wgpu::CompareFunction::NotEqual,
        CompareFunction::GreaterEqual => wgpu::CompareFunction::GreaterEqual,
        CompareFunction::Always => wgpu::CompareFunction::Always,
    }
}

/// Samplers made from sampler states, each made once.
#[derive(Default)]
pub struct Samplers {
    cache: Mutex<HashMap<[u32; 9], Arc<wgpu::Sampler>>>,
}

impl Samplers {
    /// The sampler for a sampler state, from the cache when an equal state was seen before.
    pub fn get(&self, gpu: &Gpu, s: &SamplerState) -> Arc<wgpu::Sampler> {
        let wrap = |w: WrapMode| w as u32;
        let key = [
            wrap(s.wrap.s),
            wrap(s.wrap.t),
            wrap(s.wrap.r),
            s.mag as u32,
            s.min as u32,
            s.anisotropy,
            s.lod.min.to_bits(),
            s.lod.max.to_bits(),
            s.compare.map_or(0, |c| c as u32 + 1),
        ];
        let Ok(mut cache) = self.cache.lock() else {
            return Arc::new(create_sampler(gpu, s));
        };
        cache
            .entry(key)
            .or_insert_with(|| Arc::new(create_sampler(gpu, s)))
            .clone()
    }

    pub fn len(&self) -> usize {
        self.cache.lock().map_or(0, |c| c.len())
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

fn create_sampler(gpu: &Gpu, s: &SamplerState) -> wgpu::Sampler {
    let address = |w: WrapMode| match w {
        WrapMode::Repeat => wgpu::AddressMode::Repeat,
        WrapMode::MirroredRepeat => wgpu::AddressMode::MirrorRepeat,
        WrapMode::ClampToEdge => wgpu::AddressMode::ClampToEdge,
    };
    let filter = |linear: bool| {
        if linear {
            wgpu::FilterMode::Linear
        } else {
            wgpu::FilterMode::Nearest
        }
    };
    let (min, mip, lod_max) = match s.min {
        // Without a mipmap filter GL samples the base level only.
        MinFilter::Nearest => (false, false, 0.0),
        MinFilter::Linear => (true, false, 0.0),
        MinFilter::NearestMipmapNearest => (false, false, s.lod.max),
        MinFilter::LinearMipmapNearest => (true, false, s.lod.max),
        MinFilter::NearestMipmapLinear => (false, true, s.lod.max),
        MinFilter::LinearMipmapLinear => (true, true, s.lod.max),
    };
    gpu.device.create_sampler(&wgpu::SamplerDescriptor {
        label: None,
        address_mode_u: address(s.wrap.s),
        address_mode_v: address(s.wrap.t),
        address_mode_w: address(s.wrap.r),
        mag_filter: filter(s.mag == MagFilter::Linear),
        min_filter: filter(min),
        mipmap_filter: if mip {
            wgpu::MipmapFilterMode::Linear
        } else {
            wgpu::MipmapFilterMode::Nearest
        },
        lod_min_clamp: s.lod.min.min(lod_max),
        lod_max_clamp: lod_max,
        compare: s.compare.map(compare),
        anisotropy_clamp: s.anisotropy.clamp(1, 16) as u16,
        border_color: None,
    })
}

/// A mesh on the GPU: one buffer of four floats per vertex per attribute.
pub struct GpuMesh {
    streams: HashMap<AttributeSemantic, wgpu::Buffer>,
    index: wgpu::Buffer,
    index_count: u32,
}

impl GpuMesh {
    /// Uploads a mesh, computing normals and tangents it lacks.
    ///
    /// # Errors
    /// wgpu rejected a buffer (out of memory).
    pub fn upload(gpu: &Gpu, mesh: &Mesh, label: &str) -> Result<GpuMesh> {
        let mut mesh = mesh.clone();
        if mesh.normals.is_none() {
            mesh.compute_normals();
        }
        if mesh.tangents.is_none() {
            mesh.compute_tangents();
        }
        use wgpu::util::DeviceExt as _;
        let make = |data: Vec<Vec4>| {
            gpu.device
                .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                    label: Some(label),
                    contents: bytemuck::cast_slice(&data),
                    usage: wgpu::BufferUsages::VERTEX,
                })
        };
        gpu.scoped(label, "the mesh buffers", || {
            let mut streams = HashMap::new();
            streams.insert(
                AttributeSemantic::Position,
                make(mesh.positions.iter().map(|p| p.extend(1.0)).collect()),
            );
            if let Some(n) = &mesh.normals {
                streams.insert(
                    AttributeSemantic::Normal,
                    make(n.iter().map(|v| v.extend(0.0)).collect()),
                );
            }
            if let Some(t) = &mesh.texcoords {
                let uv: Vec<Vec4> = t.iter().map(|v| Vec4::new(v.x, v.y, 0.0, 1.0)).collect();
                // GL's gl_MultiTexCoord1–7 read the mesh's one set too.
                for set in 1..8 {
                    if let Some(s) = AttributeSemantic::tex_coord(set) {
                        streams.insert(s, make(uv.clone()));
                    }
                }
                streams.insert(AttributeSemantic::TexCoord, make(uv));
            }
            if let Some(t) = &mesh.tangents {
                streams.insert(AttributeSemantic::Tangent, make(t.clone()));
            }
            streams.insert(
                AttributeSemantic::Color,
                make(vec![Vec4::ONE; mesh.positions.len()]),
            );
            // GL's initial current secondary colour and fog coordinate.
            streams.insert(
                AttributeSemantic::SecondaryColor,
                make(vec![Vec4::W; mesh.positions.len()]),
            );
            streams.insert(
                AttributeSemantic::FogCoord,
                make(vec![Vec4::ZERO; mesh.positions.len()]),
            );
            let index = gpu
                .device
                .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                    label: Some(label),
                    contents: bytemuck::cast_slice(&mesh.indices),
                    usage: wgpu::BufferUsages::INDEX,
                });
            GpuMesh {
                streams,
                index,
                index_count: mesh.indices.len() as u32,
            }
        })
    }
}

/// One object ready to draw: pipeline, mesh, bound units and its uniform buffer.
pub struct Draw {
    pub label: String,
    pipeline: Arc<Pipeline>,
    mesh: Arc<GpuMesh>,
    uniform_buffer: Option<wgpu::Buffer>,
    uniform_group: wgpu::BindGroup,
    texture_group: wgpu::BindGroup,
    pub uniforms: Uniforms,
    pub model_to_world: glam::Mat4,
    /// The object's material (GL's `gl_FrontMaterial`).
    pub material: crate::uniforms::Material,
}

impl Draw {
    /// Binds the units' textures and samplers to the pipeline's effect.
    ///
    /// # Errors
    /// A unit the effect samples has nothing bound or a texture of the wrong kind, the mesh
    /// lacks an attribute the effect reads, or wgpu rejected a bind group.
    pub fn new(
        gpu: &Gpu,
        samplers: &Samplers,
        label: &str,
        pipeline: Arc<Pipeline>,
        mesh: Arc<GpuMesh>,
        units: &Units,
        uniforms: Uniforms,
    ) -> Result<Draw> {
        let effect = pipeline.effect.clone();
        let b = &effect.bundle;
        let name = b.name.as_str();
        for (semantic, input) in pipeline.inputs.iter().zip(&b.vertex_inputs) {
            if !mesh.streams.contains_key(semantic) {
                return Err(Error::VertexInput {
                    effect: name.into(),
                    input: input.name.clone(),
                    message: format!(
                        "reads {semantic:?}, which the mesh does not have (generate texture coordinates with `texgen`)"
                    ),
                });
            }
        }
        let bound = units.resolve(name, &b.textures)?;
        let sampler_list: Vec<Arc<wgpu::Sampler>> = b
            .textures
            .iter()
            .map(|t: &TextureBinding| samplers.get(gpu, &t.sampler_state))
            .collect();
        gpu.scoped(name, "the bind groups", || {
            let uniform_buffer = b.uniform_block.as_ref().map(|u| {
                gpu.device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some(label),
                    size: u64::from(u.size.max(16)),
                    usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                    mapped_at_creation: false,
                })
            });
            let uniform_entries: Vec<wgpu::BindGroupEntry> =
                match (&b.uniform_block, &uniform_buffer) {
                    (Some(u), Some(buf)) => vec![wgpu::BindGroupEntry {
                        binding: u.slot.binding,
                        resource: buf.as_entire_binding(),
                    }],
                    _ => vec![],
                };
            let mut texture_entries = Vec::new();
            for ((t, tex), sampler) in b.textures.iter().zip(&bound).zip(&sampler_list) {
                texture_entries.push(wgpu::BindGroupEntry {
                    binding: t.texture.binding,
                    resource: wgpu::BindingResource::TextureView(&tex.view),
                });
                texture_entries.push(wgpu::BindGroupEntry {
                    binding: t.sampler.binding,
                    resource: wgpu::BindingResource::Sampler(sampler),
                });
            }
            let uniform_group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some(label),
                layout: &pipeline.uniform_layout,
                entries: &uniform_entries,
            });
            let texture_group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some(label),
                layout: &pipeline.texture_layout,
                entries: &texture_entries,
            });
            Draw {
                label: label.into(),
                pipeline: pipeline.clone(),
                mesh: mesh.clone(),
                uniform_buffer,
                uniform_group,
                texture_group,
                uniforms,
                model_to_world: glam::Mat4::IDENTITY,
                material: Default::default(),
            }
        })
    }

    pub fn effect(&self) -> &Effect {
        &self.pipeline.effect
    }
}

/// The offscreen attachments of a target, kept between frames.
pub struct Attachments {
    target: Target,
    color: wgpu::Texture,
    resolve: Option<wgpu::Texture>,
    depth: wgpu::Texture,
    readback: wgpu::Buffer,
    padded_row: u32,
    timestamps: Option<Timestamps>,
}

/// Two timestamps around the render pass, resolved and read back with the frame.
struct Timestamps {
    queries: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    readback: wgpu::Buffer,
    period_ns: f32,
}

impl Attachments {
    /// # Errors
    /// The target is invalid or too large for the device.
    pub fn new(gpu: &Gpu, target: Target) -> Result<Attachments> {
        target.check()?;
        let size = wgpu::Extent3d {
            width: target.width,
            height: target.height,
            depth_or_array_layers: 1,
        };
        let texture = |format, samples, usage| {
            gpu.device.create_texture(&wgpu::TextureDescriptor {
                label: Some("effectc frame"),
                size,
                mip_level_count: 1,
                sample_count: samples,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let bytes_per_pixel = match target.format {
            ColorFormat::Srgb8 => 4,
            ColorFormat::Float32 => 16,
        };
        // Rows of a texture-to-buffer copy are padded to 256 bytes.
        let padded_row = (target.width * bytes_per_pixel)
            .div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT)
            * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        gpu.scoped("(frame)", "the frame attachments", || {
            let copy = wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC;
            let (color, resolve) = if target.msaa > 1 {
                (
                    texture(
                        target.format.wgpu(),
                        target.msaa,
                        wgpu::TextureUsages::RENDER_ATTACHMENT,
                    ),
                    Some(texture(target.format.wgpu(), 1, copy)),
                )
            } else {
                (texture(target.format.wgpu(), 1, copy), None)
            };
            Attachments {
                target,
                color,
                resolve,
                depth: texture(
                    DEPTH_FORMAT,
                    target.msaa,
                    wgpu::TextureUsages::RENDER_ATTACHMENT,
                ),
                readback: gpu.device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("effectc readback"),
                    size: u64::from(padded_row) * u64::from(target.height),
                    usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
                    mapped_at_creation: false,
                }),
                padded_row,
                timestamps: gpu
                    .device
                    .features()
                    .contains(wgpu::Features::TIMESTAMP_QUERY)
                    .then(|| Timestamps {
                        queries: gpu.device.create_query_set(&wgpu::QuerySetDescriptor {
                            label: Some("effectc pass time"),
                            ty: wgpu::QueryType::Timestamp,
                            count: 2,
                        }),
                        resolve: gpu.device.create_buffer(&wgpu::BufferDescriptor {
                            label: Some("effectc pass time"),
                            size: 16,
                            usage: wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
                            mapped_at_creation: false,
                        }),
                        readback: gpu.device.create_buffer(&wgpu::BufferDescriptor {
                            label: Some("effectc pass time"),
                            size: 16,
                            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
                            mapped_at_creation: false,
                        }),
                        period_ns: gpu.queue.get_timestamp_period(),
                    }),
            }
        })
    }

    pub fn target(&self) -> Target {
        self.target
    }
}

/// Renders the draws in order into the attachments, cleared to `clear` (linear RGBA), and
/// reads the frame back.
///
/// # Errors
/// WebGPU's clip depth (0 ≤ z ≤ w) to GL's (−w ≤ z ≤ w): z ↦ 2z − w.
pub const GL_FROM_WEBGPU_DEPTH: glam::Mat4 = glam::Mat4::from_cols(
    glam::Vec4::X,
    glam::Vec4::Y,
    glam::Vec4::new(0.0, 0.0, 2.0, 0.0),
    glam::Vec4::new(0.0, 0.0, -1.0, 1.0),
);

/// A draw's pipeline was built for another target, wgpu reported an error, the device was
/// lost, or the readback timed out.
pub fn render(
    gpu: &Gpu,
    attachments: &Attachments,
    clear: [f64; 4],
    draws: &mut [Draw],
    frame_state: &crate::uniforms::Frame,
) -> Result<Frame> {
    let target = attachments.target;
    for d in draws.iter_mut() {
        let mut state = *frame_state;
        state.model_to_world = d.model_to_world;
        state.material = d.material;
        if d.pipeline.effect.bundle.view == effectc_compiler::effect::ViewMode::RotationOnly {
            state.world_to_view.w_axis = glam::Vec4::W;
        }
        if d.pipeline.effect.bundle.clip_depth == effectc_compiler::effect::ClipDepth::Gl {
            // z_gl = 2 z − w: the GL-style projection a ported program would build; the vertex
            // stage maps it back to WebGPU's range.
            state.view_to_clip = GL_FROM_WEBGPU_DEPTH * state.view_to_clip;
        }
        d.uniforms.fill_semantics(&state);
        if let Some(buf) = &d.uniform_buffer {
            gpu.queue.write_buffer(buf, 0, d.uniforms.bytes());
        }
    }
    let frame = gpu.scoped("(frame)", "the frame", || {
        let color_view = attachments.color.create_view(&Default::default());
        let resolve_view = attachments
            .resolve
            .as_ref()
            .map(|t| t.create_view(&Default::default()));
        let depth_view = attachments.depth.create_view(&Default::default());
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("effectc frame"),
            });
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("effectc frame"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &color_view,
                    depth_slice: None,
                    resolve_target: resolve_view.as_ref(),
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color {
                            r: clear[0],
                            g: clear[1],
                            b: clear[2],
                            a: clear[3],
                        }),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &depth_view,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: attachments.timestamps.as_ref().map(|t| {
                    wgpu::RenderPassTimestampWrites {
                        query_set: &t.queries,
                        beginning_of_pass_write_index: Some(0),
                        end_of_pass_write_index: Some(1),
                    }
                }),
                occlusion_query_set: None,
                multiview_mask: None,
            });
            for d in draws.iter() {
                pass.set_pipeline(&d.pipeline.pipeline);
                pass.set_bind_group(0, &d.uniform_group, &[]);
                pass.set_bind_group(1, &d.texture_group, &[]);
                for (slot, semantic) in d.pipeline.inputs.iter().enumerate() {
                    if let Some(buf) = d.mesh.streams.get(semantic) {
                        pass.set_vertex_buffer(slot as u32, buf.slice(..));
                    }
                }
                pass.set_index_buffer(d.mesh.index.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..d.mesh.index_count, 0, 0..1);
            }
        }
        let source = attachments.resolve.as_ref().unwrap_or(&attachments.color);
        encoder.copy_texture_to_buffer(
            source.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &attachments.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(attachments.padded_row),
                    rows_per_image: Some(target.height),
                },
            },
            wgpu::Extent3d {
                width: target.width,
                height: target.height,
                depth_or_array_layers: 1,
            },
        );
        if let Some(t) = &attachments.timestamps {
            encoder.resolve_query_set(&t.queries, 0..2, &t.resolve, 0);
            encoder.copy_buffer_to_buffer(&t.resolve, 0, &t.readback, 0, 16);
        }
        gpu.queue.submit([encoder.finish()]);
    });
    // A pipeline built for another target shows up here as a validation error.
    frame?;
    read_back(gpu, attachments)
}

fn read_back(gpu: &Gpu, a: &Attachments) -> Result<Frame> {
    let slice = a.readback.slice(..);
    let (tx, rx) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |r| {
        let _ = tx.send(r);
    });
    let (ttx, trx) = std::sync::mpsc::channel();
    if let Some(t) = &a.timestamps {
        t.readback
            .slice(..)
            .map_async(wgpu::MapMode::Read, move |r| {
                let _ = ttx.send(r);
            });
    }
    gpu.wait("reading the frame back")?;
    let gpu_ms = a.timestamps.as_ref().and_then(|t| {
        trx.recv_timeout(crate::gpu::GPU_TIMEOUT).ok()?.ok()?;
        let ms = {
            let view = t.readback.slice(..).get_mapped_range().ok()?;
            let at =
                |i: usize| u64::from_le_bytes(view[i * 8..i * 8 + 8].try_into().unwrap_or([0; 8]));
            at(1).saturating_sub(at(0)) as f64 * f64::from(t.period_ns) / 1e6
        };
        t.readback.unmap();
        Some(ms)
    });
    match rx.recv_timeout(crate::gpu::GPU_TIMEOUT) {
        Ok(Ok(())) => {}
        Ok(Err(e)) => {
            return Err(Error::DeviceLost {
                message: format!("mapping the readback buffer failed: {e}"),
            });
        }
        Err(_) => {
            return Err(Error::Timeout {
                doing: "mapping the readback buffer".into(),
                seconds: crate::gpu::GPU_TIMEOUT.as_secs(),
            });
        }
    }
    let t = a.target;
    let row_bytes = match t.format {
        ColorFormat::Srgb8 => t.width as usize * 4,
        ColorFormat::Float32 => t.width as usize * 16,
    };
    let pixels = {
        let view = slice.get_mapped_range().map_err(|e| Error::DeviceLost {
            message: format!("the readback buffer is not readable: {e}"),
        })?;
        let mut bytes = Vec::with_capacity(row_bytes * t.height as usize);
        for row in view.chunks(a.padded_row as usize).take(t.height as usize) {
            bytes.extend_from_slice(&row[..row_bytes]);
        }
        match t.format {
            ColorFormat::Srgb8 => Pixels::Rgba8(bytes),
            ColorFormat::Float32 => Pixels::Rgba32F(
                bytes
                    .chunks_exact(4)
                    .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
                    .collect(),
            ),
        }
    };
    a.readback.unmap();
    Ok(Frame {
        width: t.width,
        height: t.height,
        pixels,
        gpu_ms,
    })
}
