//! Pipelines and draws: turns an [`Effect`](crate::Effect) into a wgpu render pipeline whose
//! bind group layouts come from the bundle's tables, binds texture units and uniforms to it, and
//! renders draws into an offscreen target that is read back as a [`Frame`](crate::Frame).
//!
//! Consumes effects, meshes, [`Units`](crate::Units) and uniforms; produces frames. One step
//! per file:
//! - `pipeline.rs`: [`Pipeline`], an effect's render pipeline and bind group layouts;
//! - `samplers.rs`: [`Samplers`], sampler states made into wgpu samplers once each;
//! - `target.rs`: [`Target`] and [`ColorFormat`], the frame's size and format, and its
//!   [`Attachments`];
//! - `draw.rs`: [`GpuMesh`] and [`Draw`], what one object binds;
//! - `pass.rs`: [`render`], the render pass over the draws and the readback;
//! - `depth.rs`: [`DepthPipeline`], depth-only drawing for shadow maps;
//! - `bake.rs`: [`LightBaker`], light maps baked in a mesh's light-map layout;
//! - `mips.rs`: [`MipGenerator`], rendered textures' mip chains made on the GPU;
//! - `readback.rs`: [`read_back_texels`], a texture's every level read back.
//!
//! This file holds [`Via`], the shader form wgpu is given.

mod bake;
mod depth;
mod draw;
mod mips;
mod pass;
mod pipeline;
mod readback;
mod samplers;
mod target;

pub use crate::uniforms::{GL_FROM_WEBGPU_DEPTH, draw_state};
pub use bake::{LightBaker, Lighting};
pub use depth::{DepthPipeline, SHADOW_FORMAT};
pub use draw::{Draw, GpuMesh};
pub use mips::{MipGenerator, levels as mip_levels};
pub use pass::{render, render_into};
pub use pipeline::Pipeline;
pub use readback::texels as read_back_texels;
pub use samplers::{Samplers, sampler_descriptor};
pub use target::{Attachments, ColorFormat, Target};

/// One object of the runtime's own pipelines (a shadow caster, a light-mapped object): its mesh,
/// where it is, and a uniform buffer of its own bound at binding 0 of the pipeline's layout.
pub struct OwnDraw {
    mesh: std::sync::Arc<GpuMesh>,
    pub model_to_world: glam::Mat4,
    buffer: wgpu::Buffer,
    group: wgpu::BindGroup,
}

/// Shadow casters and light-mapped objects are the same kind of draw.
pub type DepthDraw = OwnDraw;
pub type BakeDraw = OwnDraw;

impl OwnDraw {
    /// `mesh` with a uniform buffer of `size` bytes bound by `layout`.
    fn new(
        gpu: &crate::Gpu,
        layout: &wgpu::BindGroupLayout,
        size: u64,
        mesh: std::sync::Arc<GpuMesh>,
        label: &str,
    ) -> OwnDraw {
        let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(label),
            layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: buffer.as_entire_binding(),
            }],
        });
        OwnDraw {
            mesh,
            model_to_world: glam::Mat4::IDENTITY,
            buffer,
            group,
        }
    }
}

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
