//! The frame a draw goes into: its size, colour format and sample count ([`Target`]), and the
//! offscreen attachments made for it once and kept between frames ([`Attachments`]: colour,
//! MSAA resolve, depth and their views, the readback buffer, and the pass timestamps when the
//! frame's GPU time is asked for).
//!
//! Consumes a [`Target`]; produces [`Attachments`] that the render pass draws into.

use effectc_compiler::effect::FramebufferSrgb;

use crate::Gpu;
use crate::error::{Error, Result};

/// The colour format of a frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ColorFormat {
    /// 8 bits a channel, what a PNG holds (`rgba8unorm`, or `rgba8unorm-srgb` for an sRGB
    /// target).
    #[default]
    Rgba8,
    /// 32-bit float, for exact numeric checks (no blending, no MSAA).
    Float32,
}

impl ColorFormat {
    pub(super) fn wgpu(self, srgb: bool) -> wgpu::TextureFormat {
        match self {
            ColorFormat::Rgba8 if srgb => wgpu::TextureFormat::Rgba8UnormSrgb,
            ColorFormat::Rgba8 => wgpu::TextureFormat::Rgba8Unorm,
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
    /// Whether the shaders' output is sRGB-encoded when stored (GL's `GL_FRAMEBUFFER_SRGB` on
    /// an sRGB framebuffer); off, it is stored as written, OpenGL's default.
    pub srgb: bool,
    /// Whether an effect may switch the encoding for its own draws (its
    /// `render: (framebuffer_srgb: …)`), as `GL_FRAMEBUFFER_SRGB` does on an sRGB-capable
    /// framebuffer such as GL's default one: a scene's frame. Off for rendered textures (RGBA8
    /// textures, where GL's switch does nothing).
    pub srgb_switchable: bool,
}

impl Target {
    pub fn new(width: u32, height: u32) -> Target {
        Target {
            width,
            height,
            format: ColorFormat::Rgba8,
            msaa: 1,
            srgb: false,
            srgb_switchable: false,
        }
    }

    /// Whether a draw of an effect whose `framebuffer_srgb` is `mode` encodes its output.
    pub fn encodes(&self, mode: FramebufferSrgb) -> bool {
        if self.srgb_switchable && self.format == ColorFormat::Rgba8 {
            mode.encodes(self.srgb)
        } else {
            self.srgb
        }
    }

    /// The colour format a draw that `encodes` (or not) writes through.
    pub(super) fn view_format(&self, encodes: bool) -> wgpu::TextureFormat {
        self.format.wgpu(encodes)
    }

    pub(super) fn check(&self) -> Result<()> {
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

/// Every target's depth buffer.
pub(super) const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// The offscreen attachments of a target, kept between frames.
pub struct Attachments {
    pub(super) target: Target,
    pub(super) color: wgpu::Texture,
    /// The single-sampled texture an MSAA frame resolves into.
    pub(super) resolve: Option<wgpu::Texture>,
    /// Views of colour, resolve and depth, made once: a frame makes nothing. (The depth texture
    /// is kept alive by its view.)
    pub(super) views: Views,
    pub(super) readback: wgpu::Buffer,
    /// Bytes per row of `readback`: a texture-to-buffer copy pads rows to 256 bytes.
    pub(super) padded_row: u32,
    /// Made by [`Attachments::time_passes`]; a frame without them pays nothing for timing.
    pub(super) timestamps: Option<Timestamps>,
}

pub(super) struct Views {
    pub(super) color: wgpu::TextureView,
    pub(super) resolve: Option<wgpu::TextureView>,
    /// Colour and resolve viewed with the other encoding, for the draws of effects that switch
    /// it (a target that is `srgb_switchable`).
    pub(super) switched: Option<(wgpu::TextureView, Option<wgpu::TextureView>)>,
    pub(super) depth: wgpu::TextureView,
}

impl Views {
    /// Colour and resolve views for draws that `encode` (or not) on `target`.
    pub(super) fn colour(
        &self,
        target: &Target,
        encode: bool,
    ) -> (&wgpu::TextureView, Option<&wgpu::TextureView>) {
        match &self.switched {
            Some((color, resolve)) if encode != target.srgb => (color, resolve.as_ref()),
            _ => (&self.color, self.resolve.as_ref()),
        }
    }
}

/// Two timestamps around the render pass, resolved and read back with the frame.
pub(super) struct Timestamps {
    pub(super) queries: wgpu::QuerySet,
    pub(super) resolve: wgpu::Buffer,
    pub(super) readback: wgpu::Buffer,
    pub(super) period_ns: f32,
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
        // Both views need view formats, which WebGPU always has and some native backends
        // (wgpu's GLES) lack: there an effect that switches the encoding is refused.
        let switchable = target.srgb_switchable
            && target.format == ColorFormat::Rgba8
            && gpu.switches_srgb_views();
        let other = [target.view_format(!target.srgb)];
        let texture = |format, samples, usage, views: bool| {
            gpu.device.create_texture(&wgpu::TextureDescriptor {
                label: Some("effectc frame"),
                size,
                mip_level_count: 1,
                sample_count: samples,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: if views { &other } else { &[] },
            })
        };
        let bytes_per_pixel = match target.format {
            ColorFormat::Rgba8 => 4,
            ColorFormat::Float32 => 16,
        };
        // Rows of a texture-to-buffer copy are padded to 256 bytes.
        let padded_row = (target.width * bytes_per_pixel)
            .div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT)
            * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        gpu.scoped("(frame)", "the frame attachments", || {
            let copy = wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC;
            let format = target.view_format(target.srgb);
            let (color, resolve) = if target.msaa > 1 {
                (
                    texture(
                        format,
                        target.msaa,
                        wgpu::TextureUsages::RENDER_ATTACHMENT,
                        switchable,
                    ),
                    Some(texture(format, 1, copy, switchable)),
                )
            } else {
                (texture(format, 1, copy, switchable), None)
            };
            let depth = texture(
                DEPTH_FORMAT,
                target.msaa,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
                false,
            );
            let view = |t: &wgpu::Texture| t.create_view(&Default::default());
            let switched_view = |t: &wgpu::Texture| {
                t.create_view(&wgpu::TextureViewDescriptor {
                    format: Some(other[0]),
                    ..Default::default()
                })
            };
            Attachments {
                target,
                views: Views {
                    color: view(&color),
                    resolve: resolve.as_ref().map(view),
                    switched: switchable
                        .then(|| (switched_view(&color), resolve.as_ref().map(switched_view))),
                    depth: view(&depth),
                },
                color,
                resolve,
                readback: gpu.device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("effectc readback"),
                    size: u64::from(padded_row) * u64::from(target.height),
                    usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
                    mapped_at_creation: false,
                }),
                padded_row,
                timestamps: None,
            }
        })
    }

    /// Makes every later frame time its render pass on the GPU ([`Frame::gpu_ms`]), where the
    /// adapter has timestamp queries; returns whether it has. Off by default: on a software
    /// rasterizer the two timestamps and their readback cost a frame more than it measures.
    ///
    /// [`Frame::gpu_ms`]: crate::Frame::gpu_ms
    pub fn time_passes(&mut self, gpu: &Gpu) -> bool {
        if self.timestamps.is_some() {
            return true;
        }
        if !gpu
            .device
            .features()
            .contains(wgpu::Features::TIMESTAMP_QUERY)
        {
            return false;
        }
        let buffer = |usage| {
            gpu.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("effectc pass time"),
                size: 16,
                usage,
                mapped_at_creation: false,
            })
        };
        self.timestamps = Some(Timestamps {
            queries: gpu.device.create_query_set(&wgpu::QuerySetDescriptor {
                label: Some("effectc pass time"),
                ty: wgpu::QueryType::Timestamp,
                count: 2,
            }),
            resolve: buffer(wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC),
            readback: buffer(wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST),
            period_ns: gpu.queue.get_timestamp_period(),
        });
        true
    }

    pub fn target(&self) -> Target {
        self.target
    }
}
