//! The library's `texture` effect drawn with wgpu alone: no effectc runtime, no hand-written
//! std140 struct, no binding numbers typed in. Everything the draw needs about the effect comes
//! from the module effectc-build generated in `build.rs` (`effects::texture`): the WGSL and entry
//! points, the `Uniforms` struct, the `Vertex` struct and its buffer layout, the bind group
//! layouts, the texture unit's slots and sampler, and the render state.
//!
//! [`draw`] renders a textured quad (a checkerboard) into an offscreen target and reads it back.

#![deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use wgpu::util::DeviceExt as _;

/// Every library effect, as effectc-build generated it.
pub mod effects {
    include!(concat!(env!("OUT_DIR"), "/effectc/effects.rs"));
}

use effects::texture;

/// Checker cells across the texture, and its size in texels.
pub const CELLS: u32 = 8;
pub const TEXELS: u32 = 64;
/// The two cell colours and the background, RGBA8.
pub const LIGHT: [u8; 4] = [240, 200, 40, 255];
pub const DARK: [u8; 4] = [30, 60, 160, 255];
pub const BACKGROUND: [u8; 4] = [0, 0, 0, 255];
/// The quad spans −EXTENT to EXTENT in x and y of clip space.
pub const EXTENT: f32 = 0.75;

/// A frame read back: `width` × `height` RGBA8 texels, top row first.
#[derive(Clone, Debug)]
pub struct Frame {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
}

impl Frame {
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let i = ((y * self.width + x) * 4) as usize;
        let mut p = [0; 4];
        if let Some(s) = self.rgba.get(i..i + 4) {
            p.copy_from_slice(s);
        }
        p
    }
}

#[derive(Debug)]
pub enum Error {
    /// wgpu found no adapter (on a machine without a GPU, install Mesa's lavapipe:
    /// `apt-get install mesa-vulkan-drivers`).
    NoAdapter(String),
    Device(String),
    Readback(String),
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Error::NoAdapter(e) => write!(
                f,
                "no GPU adapter ({e}); without a GPU, install Mesa's lavapipe (mesa-vulkan-drivers)"
            ),
            Error::Device(e) => write!(f, "the adapter refused a device: {e}"),
            Error::Readback(e) => write!(f, "reading the frame back failed: {e}"),
        }
    }
}

impl std::error::Error for Error {}

/// The checkerboard, `CELLS` × `CELLS` cells over `TEXELS`² texels, top row first.
pub fn checker() -> Vec<u8> {
    let cell = TEXELS / CELLS;
    (0..TEXELS * TEXELS)
        .flat_map(|i| {
            let (x, y) = (i % TEXELS / cell, i / TEXELS / cell);
            if (x + y) % 2 == 0 { LIGHT } else { DARK }
        })
        .collect()
}

/// Draws the quad at `width` × `height`.
///
/// # Errors
/// No adapter, no device, or the readback failed.
pub fn draw(width: u32, height: u32) -> Result<Frame, Error> {
    let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
    desc.backends = wgpu::Backends::PRIMARY;
    let instance = wgpu::Instance::new(desc);
    let adapter = pollster::block_on(instance.request_adapter(&Default::default()))
        .map_err(|e| Error::NoAdapter(e.to_string()))?;
    let (device, queue) = pollster::block_on(adapter.request_device(&Default::default()))
        .map_err(|e| Error::Device(e.to_string()))?;

    // The stages, as the effect's bundle has them.
    let module = |wgsl: &str| {
        device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: None,
            source: wgpu::ShaderSource::Wgsl(wgsl.into()),
        })
    };
    let (vs, fs) = (module(texture::VERTEX_WGSL), module(texture::FRAGMENT_WGSL));

    // One bind group layout per group the effect uses, straight from the generated entries.
    let layouts: Vec<wgpu::BindGroupLayout> = texture::BIND_GROUPS
        .iter()
        .map(|entries| {
            device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: None,
                entries,
            })
        })
        .collect();
    let layout_refs: Vec<Option<&wgpu::BindGroupLayout>> = layouts.iter().map(Some).collect();
    let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: None,
        bind_group_layouts: &layout_refs,
        immediate_size: 0,
    });
    let color_format = wgpu::TextureFormat::Rgba8Unorm;
    let depth_format = wgpu::TextureFormat::Depth32Float;
    let buffers: Vec<Option<wgpu::VertexBufferLayout>> =
        texture::VERTEX_BUFFERS.iter().cloned().map(Some).collect();
    let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(texture::NAME),
        layout: Some(&pipeline_layout),
        vertex: wgpu::VertexState {
            module: &vs,
            entry_point: Some(texture::VERTEX_ENTRY),
            compilation_options: Default::default(),
            buffers: &buffers,
        },
        primitive: wgpu::PrimitiveState {
            cull_mode: texture::CULL_MODE,
            ..Default::default()
        },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: depth_format,
            depth_write_enabled: Some(texture::DEPTH_WRITE),
            depth_compare: Some(texture::DEPTH_COMPARE),
            stencil: Default::default(),
            bias: Default::default(),
        }),
        multisample: Default::default(),
        fragment: Some(wgpu::FragmentState {
            module: &fs,
            entry_point: Some(texture::FRAGMENT_ENTRY),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format: color_format,
                blend: texture::BLEND,
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    });

    // A quad facing the viewer, wound counter-clockwise: front faces survive back-face culling.
    let e = EXTENT;
    let vertex = |x: f32, y: f32, u: f32, v: f32| texture::Vertex {
        position: [x, y, 0.0],
        texcoord: [u, v],
    };
    let vertices = [
        vertex(-e, -e, 0.0, 1.0),
        vertex(e, -e, 1.0, 1.0),
        vertex(e, e, 1.0, 0.0),
        vertex(-e, e, 0.0, 0.0),
    ];
    let indices: [u16; 6] = [0, 1, 2, 0, 2, 3];
    let vertex_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: None,
        contents: bytemuck::cast_slice(&vertices),
        usage: wgpu::BufferUsages::VERTEX,
    });
    let index_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: None,
        contents: bytemuck::cast_slice(&indices),
        usage: wgpu::BufferUsages::INDEX,
    });

    // The uniform block: identity transforms, so the quad is drawn where its positions say.
    const IDENTITY: [[f32; 4]; 4] = [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    let uniforms = texture::Uniforms {
        model_to_world: IDENTITY,
        world_to_view: IDENTITY,
        view_to_clip: IDENTITY,
    };
    let uniform_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: None,
        contents: bytemuck::bytes_of(&uniforms),
        usage: wgpu::BufferUsages::UNIFORM,
    });

    // The texture on unit 0, with the sampler state the effect file gives it.
    let unit = &texture::textures::DIFFUSE_MAP;
    let texels = device.create_texture_with_data(
        &queue,
        &wgpu::TextureDescriptor {
            label: Some(unit.uniform),
            size: wgpu::Extent3d {
                width: TEXELS,
                height: TEXELS,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::Rgba8Unorm,
            usage: wgpu::TextureUsages::TEXTURE_BINDING,
            view_formats: &[],
        },
        wgpu::util::TextureDataOrder::LayerMajor,
        &checker(),
    );
    let view = texels.create_view(&wgpu::TextureViewDescriptor {
        dimension: Some(unit.view_dimension),
        ..Default::default()
    });
    let sampler = device.create_sampler(&unit.sampler_descriptor);

    // Each resource at the slot the bundle gives it.
    let mut entries: Vec<Vec<wgpu::BindGroupEntry>> = vec![Vec::new(); layouts.len()];
    let mut put = |slot: effects::Slot, resource| {
        if let Some(group) = entries.get_mut(slot.group as usize) {
            group.push(wgpu::BindGroupEntry {
                binding: slot.binding,
                resource,
            });
        }
    };
    put(texture::UNIFORM_SLOT, uniform_buffer.as_entire_binding());
    put(unit.texture, wgpu::BindingResource::TextureView(&view));
    put(unit.sampler, wgpu::BindingResource::Sampler(&sampler));
    let groups: Vec<wgpu::BindGroup> = layouts
        .iter()
        .zip(&entries)
        .map(|(layout, entries)| {
            device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: None,
                layout,
                entries,
            })
        })
        .collect();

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
        color_format,
        wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
    );
    let depth = target(depth_format, wgpu::TextureUsages::RENDER_ATTACHMENT);
    let padded_row = (width * 4).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT)
        * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: None,
        size: u64::from(padded_row * height),
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });

    let color_view = color.create_view(&Default::default());
    let depth_view = depth.create_view(&Default::default());
    let mut encoder = device.create_command_encoder(&Default::default());
    {
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: None,
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &color_view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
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
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(&pipeline);
        for (i, g) in groups.iter().enumerate() {
            pass.set_bind_group(i as u32, g, &[]);
        }
        pass.set_vertex_buffer(0, vertex_buffer.slice(..));
        pass.set_index_buffer(index_buffer.slice(..), wgpu::IndexFormat::Uint16);
        pass.draw_indexed(0..indices.len() as u32, 0, 0..1);
    }
    encoder.copy_texture_to_buffer(
        color.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &readback,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded_row),
                rows_per_image: Some(height),
            },
        },
        wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
    );
    queue.submit([encoder.finish()]);
    let (tx, rx) = std::sync::mpsc::channel();
    readback.slice(..).map_async(wgpu::MapMode::Read, move |r| {
        let _ = tx.send(r);
    });
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| Error::Readback(e.to_string()))?;
    rx.recv()
        .map_err(|e| Error::Readback(e.to_string()))?
        .map_err(|e| Error::Readback(e.to_string()))?;
    let mapped = readback
        .slice(..)
        .get_mapped_range()
        .map_err(|e| Error::Readback(e.to_string()))?;
    let mut rgba = Vec::with_capacity((width * height * 4) as usize);
    for row in mapped.chunks(padded_row as usize).take(height as usize) {
        rgba.extend_from_slice(&row[..(width * 4) as usize]);
    }
    Ok(Frame {
        width,
        height,
        rgba,
    })
}
