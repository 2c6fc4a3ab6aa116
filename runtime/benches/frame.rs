//! Frame time and time to first frame on whatever adapter wgpu finds (lavapipe without a GPU).
//!
//! - `frame/SCENE`: one warm frame of each demo scene (render + readback).
//! - `overhead/runtime` vs `overhead/hand-written`: the texture scene through the runtime, and
//!   the same frame drawn by a minimal wgpu program written by hand (same WGSL, same texels,
//!   one interleaved vertex buffer); the frames are checked to be identical first.
//! - `first_frame/skybox`, `first_frame/showcase`: open a device, load the scene (compile its
//!   effects, build pipelines, make textures and meshes) and render its first frame, with
//!   Mesa's shader cache off; `first_frame/library` does the same for one scene holding every
//!   demo scene's objects — the whole library compiled, built and drawn, which is what a
//!   runtime that loads everything up front pays before its first frame.
//!
//! `cargo bench -p effectc-runtime --bench frame` (criterion; results in target/criterion).

#![allow(clippy::panic, clippy::unwrap_used, clippy::expect_used)] // a benchmark, not library code

use std::path::{Path, PathBuf};
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use effectc_runtime::mesh::MeshSource;
use effectc_runtime::texture::{Procedural, Texture};
use effectc_runtime::{Backend, Effect, Gpu, Scene, scene};
use wgpu::util::DeviceExt as _;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn ron_files(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .collect();
    v.sort();
    v
}

fn frames(c: &mut Criterion) {
    let gpu = Gpu::new(Backend::Auto).unwrap();
    eprintln!("adapter: {}", gpu.describe());
    let mut group = c.benchmark_group("frame");
    group
        .sample_size(30)
        .measurement_time(Duration::from_secs(3));
    for path in ron_files(&root().join("effects/scenes")) {
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        let mut s = Scene::load(&gpu, &path, &Default::default()).unwrap();
        s.render(&gpu).unwrap(); // the first frame compiles Mesa's shaders
        group.bench_function(&name, |b| b.iter(|| s.render(&gpu).unwrap()));
    }
    group.finish();
}

/// The texture scene, written against wgpu directly.
struct HandWritten {
    pipeline: wgpu::RenderPipeline,
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    index_count: u32,
    uniforms: wgpu::Buffer,
    groups: [wgpu::BindGroup; 2],
    color: wgpu::Texture,
    depth: wgpu::Texture,
    readback: wgpu::Buffer,
}

const SIZE: u32 = 256;

impl HandWritten {
    fn new(gpu: &Gpu) -> HandWritten {
        let device = &gpu.device;
        let effect = Effect::compile(&root().join("effects/texture.ron"), &[]).unwrap();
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
        let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
            label: None,
            size: 192,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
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
        let layout0 = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: None,
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: all,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let layout1 = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: None,
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: all,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: all,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ],
        });
        let groups = [
            device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: None,
                layout: &layout0,
                entries: &[wgpu::BindGroupEntry {
                    binding: 0,
                    resource: uniforms.as_entire_binding(),
                }],
            }),
            device.create_bind_group(&wgpu::BindGroupDescriptor {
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
            }),
        ];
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
        let target = |format, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: None,
                size: wgpu::Extent3d {
                    width: SIZE,
                    height: SIZE,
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
        HandWritten {
            pipeline,
            vertices,
            indices,
            index_count: mesh.indices.len() as u32,
            uniforms,
            groups,
            color: target(
                wgpu::TextureFormat::Rgba8UnormSrgb,
                wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            ),
            depth: target(
                wgpu::TextureFormat::Depth32Float,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            ),
            readback: device.create_buffer(&wgpu::BufferDescriptor {
                label: None,
                size: u64::from(SIZE * 4 * SIZE),
                usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            }),
        }
    }

    fn frame(&self, gpu: &Gpu) -> Vec<u8> {
        let view =
            glam::Mat4::look_at_rh(glam::vec3(2.2, 1.8, 2.6), glam::Vec3::ZERO, glam::Vec3::Y);
        let proj = glam::Mat4::perspective_rh(60f32.to_radians(), 1.0, 0.1, 100.0);
        let mut m = [0f32; 48];
        m[..16].copy_from_slice(&glam::Mat4::IDENTITY.to_cols_array());
        m[16..32].copy_from_slice(&view.to_cols_array());
        m[32..].copy_from_slice(&proj.to_cols_array());
        gpu.queue
            .write_buffer(&self.uniforms, 0, bytemuck::cast_slice(&m));
        let color = self.color.create_view(&Default::default());
        let depth = self.depth.create_view(&Default::default());
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: None,
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &color,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color {
                            r: f64::from(0.02f32),
                            g: f64::from(0.02f32),
                            b: f64::from(0.03f32),
                            a: 1.0,
                        }),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &depth,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &self.groups[0], &[]);
            pass.set_bind_group(1, &self.groups[1], &[]);
            pass.set_vertex_buffer(0, self.vertices.slice(..));
            pass.set_index_buffer(self.indices.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..self.index_count, 0, 0..1);
        }
        encoder.copy_texture_to_buffer(
            self.color.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &self.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(SIZE * 4),
                    rows_per_image: Some(SIZE),
                },
            },
            wgpu::Extent3d {
                width: SIZE,
                height: SIZE,
                depth_or_array_layers: 1,
            },
        );
        gpu.queue.submit([encoder.finish()]);
        let slice = self.readback.slice(..);
        slice.map_async(wgpu::MapMode::Read, |_| {});
        gpu.device
            .poll(wgpu::PollType::wait_indefinitely())
            .unwrap();
        let pixels = slice.get_mapped_range().unwrap().to_vec();
        self.readback.unmap();
        pixels
    }
}

fn overhead(c: &mut Criterion) {
    let gpu = Gpu::new(Backend::Auto).unwrap();
    let path = root().join("effects/scenes/texture.ron");
    let mut s = Scene::load(&gpu, &path, &Default::default()).unwrap();
    let hand = HandWritten::new(&gpu);
    let (ours, theirs) = (s.render(&gpu).unwrap().to_rgba8(), hand.frame(&gpu));
    assert!(ours == theirs, "the two programs must draw the same frame");
    // Criterion measures one after the other, and this machine drifts between the two; the
    // ratio is also taken from interleaved frames, A B A B …, median against median.
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for _ in 0..400 {
        let t = std::time::Instant::now();
        std::hint::black_box(s.render(&gpu).unwrap());
        a.push(t.elapsed());
        let t = std::time::Instant::now();
        std::hint::black_box(hand.frame(&gpu));
        b.push(t.elapsed());
    }
    a.sort();
    b.sort();
    eprintln!(
        "overhead, interleaved medians of 400 frames: runtime {:?}, hand-written {:?}, ratio {:.3}",
        a[200],
        b[200],
        a[200].as_secs_f64() / b[200].as_secs_f64()
    );
    let mut group = c.benchmark_group("overhead");
    group
        .sample_size(50)
        .measurement_time(Duration::from_secs(4));
    group.bench_function("runtime", |b| b.iter(|| s.render(&gpu).unwrap()));
    group.bench_function("hand-written", |b| b.iter(|| hand.frame(&gpu)));
    group.finish();
}

fn first_frame(c: &mut Criterion) {
    let mut group = c.benchmark_group("first_frame");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(10));
    for name in ["skybox", "showcase"] {
        let path = root().join(format!("effects/scenes/{name}.ron"));
        group.bench_function(name, |b| {
            b.iter(|| {
                let gpu = Gpu::new(Backend::Auto).unwrap();
                let mut s = Scene::load(&gpu, &path, &Default::default()).unwrap();
                s.render(&gpu).unwrap()
            })
        });
    }
    // Every demo scene's objects in one scene, under one sky: the whole library drawn.
    let scenes_dir = root().join("effects/scenes");
    let mut library = scene::SceneFile::read(&scenes_dir.join("skybox.ron")).unwrap();
    for path in ron_files(&scenes_dir) {
        let file = scene::SceneFile::read(&path).unwrap();
        library.objects.extend(file.objects);
        library.lights = file
            .lights
            .clone()
            .into_iter()
            .chain(library.lights)
            .take(2)
            .collect();
    }
    let library_path = scenes_dir.join("library.ron"); // locates relative paths; never read
    group.bench_function("library", |b| {
        b.iter(|| {
            let gpu = Gpu::new(Backend::Auto).unwrap();
            let mut s = Scene::from_file(&gpu, library.clone(), &library_path, &Default::default())
                .unwrap();
            s.render(&gpu).unwrap()
        })
    });
    let gpu = Gpu::new(Backend::Auto).unwrap();
    for (name, path) in [
        ("skybox", scenes_dir.join("skybox.ron")),
        ("showcase", scenes_dir.join("showcase.ron")),
    ] {
        let s = Scene::load(&gpu, &path, &Default::default()).unwrap();
        eprintln!(
            "{name}: {} variants compiled: {}",
            s.report.variants.len(),
            s.report.variants.join(", ")
        );
    }
    let s = Scene::from_file(&gpu, library.clone(), &library_path, &Default::default()).unwrap();
    eprintln!(
        "library: {} variants compiled: {}",
        s.report.variants.len(),
        s.report.variants.join(", ")
    );
    group.finish();
}

fn all(c: &mut Criterion) {
    // Mesa caches compiled shaders on disk; first frames must pay for the compile.
    // SAFETY: set before any thread is started.
    unsafe { std::env::set_var("MESA_SHADER_CACHE_DISABLE", "true") };
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
        unsafe { std::env::set_var("XDG_RUNTIME_DIR", std::env::temp_dir()) };
    }
    frames(c);
    overhead(c);
    first_frame(c);
}

criterion_group!(benches, all);
criterion_main!(benches);
